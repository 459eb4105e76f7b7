#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"

using namespace vsph;

namespace {
fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vsph_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Atomic, WriteFileAppearsWhole) {
  fs::path d = fresh_dir("write");
  write_file_atomic(d / "a.json", "{\"x\": 1}\n");
  std::ifstream in(d / "a.json");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "{\"x\": 1}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  fs::remove_all(d);
}

TEST(Atomic, KilledWriterLeavesNoFileUnderFinalName) {
  fs::path d = fresh_dir("kill");
  fs::path target = d / "results.h5";
  pid_t pid = fork();
  if (pid == 0) {
    AtomicPath ap(target);
    std::ofstream out(ap.tmp());
    out << "half written" << std::flush;
    ::raise(SIGKILL);  // dies mid-write: no destructor, no commit
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(target));
  fs::remove_all(d);
}

TEST(Atomic, AbandonedPathIsRemoved) {
  fs::path d = fresh_dir("abandon");
  {
    AtomicPath ap(d / "x.txt");
    std::ofstream(ap.tmp()) << "data";
  }
  EXPECT_TRUE(fs::is_empty(d));
  fs::remove_all(d);
}

TEST(Atomic, StagingDirSwapsInAndCleansUpOnFailure) {
  fs::path d = fresh_dir("staging");
  fs::path out = d / "case" / "particles";
  {
    StagingDir s(out);
    std::ofstream(s.dir() / "particles.h5") << "v1";
    s.commit();
  }
  EXPECT_TRUE(fs::exists(out / "particles.h5"));
  {
    StagingDir s(out);  // a failed rerun keeps the old outputs
    std::ofstream(s.dir() / "particles.h5") << "v2 half";
  }
  std::ifstream in(out / "particles.h5");
  std::string v;
  in >> v;
  EXPECT_EQ(v, "v1");
  fs::path fresh = d / "new_case" / "deep" / "segmentation";
  { StagingDir s(fresh); }  // failed first run: no folder left behind
  EXPECT_FALSE(fs::exists(d / "new_case"));
  fs::remove_all(d);
}

TEST(Atomic, StagingDirRejectsFileAsParent) {
  fs::path d = fresh_dir("parentfile");
  std::ofstream(d / "afile") << "x";
  EXPECT_THROW(StagingDir(d / "afile" / "stage"), Error);
  fs::remove_all(d);
}
