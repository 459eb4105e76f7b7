// One writer per case folder: an exclusive flock on OUT/<case_id>/pipeline.lock, held while the
// driver works on the case. The kernel drops it when its holders die (kill -9 included); the
// stage processes inherit it, so a stage that outlives a killed driver still holds the case.
#pragma once
#include <filesystem>

namespace vsph::pipe {

namespace fs = std::filesystem;

class CaseLock {
 public:
  /// Takes the lock, or throws one line naming the folder and the holder's pid.
  explicit CaseLock(const fs::path& case_dir);
  ~CaseLock();
  CaseLock(const CaseLock&) = delete;
  CaseLock& operator=(const CaseLock&) = delete;
  /// The locked file's descriptor (close-on-exec; run_process passes it on to the stage).
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

}  // namespace vsph::pipe
