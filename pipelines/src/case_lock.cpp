#include "valvesph/pipelines/case_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "valvesph/core/check.hpp"
#include "valvesph/core/process.hpp"

namespace vsph::pipe {

CaseLock::CaseLock(const fs::path& case_dir) {
  const fs::path file = case_dir / "pipeline.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  VSPH_CHECK(fd_ >= 0, file.string()
                           << ": cannot open the case lock (" << std::strerror(errno) << ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {};
    ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    VSPH_CHECK(err == EWOULDBLOCK,
               file.string() << ": cannot lock the case folder (" << std::strerror(err) << ")");
    const long pid = n > 0 ? std::atol(buf) : 0;
    // A holder whose driver has ended is a stage it started (they inherit the lock).
    VSPH_CHECK(pid <= 0 || process_alive(static_cast<pid_t>(pid)),
               case_dir.string() << ": case folder in use by a stage that valvesph pid " << pid
                                 << " started and that outlived it; wait for it or stop it ("
                                 << "fuser -v " << file.string() << " names it)");
    VSPH_FAIL(case_dir.string() << ": case folder in use by another valvesph run"
                                << (pid > 0 ? " (pid " + std::to_string(pid) + ")" : "")
                                << "; wait for it to finish or stop it");
  }
  // The pid is only for the refusal message (a lock file we cannot write still locks).
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
}

CaseLock::~CaseLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace vsph::pipe
