#include "valvesph/core/atomic.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>

#include "valvesph/core/check.hpp"

namespace vsph {

std::string temp_suffix() {
  static std::atomic<unsigned> counter{0};
  return ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

AtomicPath::AtomicPath(fs::path target) : target_(std::move(target)) {
  tmp_ = target_;
  tmp_ += temp_suffix();
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicPath::commit() {
  std::error_code ec;
  fs::rename(tmp_, target_, ec);
  VSPH_CHECK(!ec, target_.string() << ": cannot move finished file into place (" << ec.message()
                                   << ")");
  committed_ = true;
}

void write_file_atomic(const fs::path& target, const std::string& content) {
  AtomicPath ap(target);
  {
    std::ofstream out(ap.tmp(), std::ios::binary);
    VSPH_CHECK(out.good(), target.string() << ": cannot open for writing");
    out << content;
    out.flush();
    VSPH_CHECK(out.good(), target.string() << ": write failed");
  }
  ap.commit();
}

StagingDir::StagingDir(fs::path final_dir) : final_(fs::absolute(std::move(final_dir))) {
  fs::path parent = final_.parent_path();
  std::error_code ec;
  if (fs::exists(parent, ec)) {
    VSPH_CHECK(fs::is_directory(parent, ec), parent.string() << ": exists and is not a folder");
  } else {
    fs::path p = parent;
    while (!p.empty() && !fs::exists(p, ec)) {
      created_root_ = p;
      if (p == p.parent_path()) break;
      p = p.parent_path();
    }
    fs::create_directories(parent, ec);
    VSPH_CHECK(!ec, parent.string() << ": cannot create folder (" << ec.message() << ")");
  }
  VSPH_CHECK(!fs::exists(final_) || fs::is_directory(final_),
             final_.string() << ": exists and is not a folder");
  staging_ = final_;
  staging_ += temp_suffix();
  fs::create_directory(staging_, ec);
  VSPH_CHECK(!ec, staging_.string() << ": cannot create folder (" << ec.message() << ")");
}

StagingDir::~StagingDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!created_root_.empty()) {
    // Remove the parents this object created, innermost first, while they are empty.
    for (fs::path p = final_.parent_path(); !p.empty(); p = p.parent_path()) {
      if (!fs::is_empty(p, ec) || ec) break;
      fs::remove(p, ec);
      if (p == created_root_) break;
    }
  }
}

void StagingDir::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_)) {
    old = final_;
    old += temp_suffix();
    fs::rename(final_, old, ec);
    VSPH_CHECK(!ec, final_.string() << ": cannot move old output aside (" << ec.message() << ")");
  }
  fs::rename(staging_, final_, ec);
  VSPH_CHECK(!ec, final_.string() << ": cannot move new output into place (" << ec.message()
                                  << ")");
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace vsph
