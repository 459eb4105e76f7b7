// Atomic outputs: everything is written under a temporary name and renamed when complete, so a
// failed or interrupted write never leaves a half-written file under the final name.
#pragma once
#include <filesystem>
#include <string>

namespace vsph {

namespace fs = std::filesystem;

/// A temporary sibling path of `target`; commit() renames it onto the target, the destructor
/// removes it if commit() was never called.
class AtomicPath {
 public:
  explicit AtomicPath(fs::path target);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const fs::path& tmp() const { return tmp_; }
  const fs::path& target() const { return target_; }
  void commit();

 private:
  fs::path target_, tmp_;
  bool committed_ = false;
};

/// Writes a whole file atomically.
void write_file_atomic(const fs::path& target, const std::string& content);

/// A stage output folder built in a staging folder beside the final one; commit() swaps it in
/// (the old folder, if any, is removed only after the new one is in place). Without commit()
/// the staging folder, and any parent folders this object created, are removed.
class StagingDir {
 public:
  explicit StagingDir(fs::path final_dir);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;
  const fs::path& dir() const { return staging_; }
  const fs::path& final_dir() const { return final_; }
  void commit();

 private:
  fs::path final_, staging_;
  fs::path created_root_;  // highest parent folder created here (removed on failure if empty)
  bool committed_ = false;
};

/// A unique suffix for temporary names (pid and a counter).
std::string temp_suffix();

}  // namespace vsph
