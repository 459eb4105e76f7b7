#include "valvesph/pipelines/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>

#include "valvesph/core/check.hpp"

namespace vsph::pipe {

namespace {

// Tracks the lines a child prints: the skip notice and its last error line.
struct LineScan {
  std::string partial, last_error, last_line;
  bool skipped = false;
  void line(const std::string& l) {
    if (l.find("is up to date, skipped") != std::string::npos) skipped = true;
    if (l.find(": error: ") != std::string::npos) last_error = l;
    if (l.find_first_not_of(" \t\r") != std::string::npos) last_line = l;
  }
};

}  // namespace

bool process_alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), {});
  auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] != 'Z';
}

ChildResult run_child(const std::vector<std::string>& argv, const fs::path& log_file,
                      const std::function<void(const std::string&)>& echo, int keep_fd) {
  VSPH_CHECK(!argv.empty(), "run_child: no command");
  std::ofstream log(log_file, std::ios::trunc);
  VSPH_CHECK(log, log_file.string() << ": cannot write the stage log");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // Stages' OpenMP threads sleep at barriers instead of spinning (unless the user chose):
  // on a machine shared with other jobs a spinning thread takes the core its partner needs
  // (2 mm aortic arch on a loaded 2-core machine: 44 s -> 21 s wall, 20.6 -> 6.5 s CPU).
  ::setenv("OMP_WAIT_POLICY", "passive", 0);
  int fds[2];
  VSPH_CHECK(::pipe2(fds, O_CLOEXEC) == 0, "pipe: " << std::strerror(errno));
  auto t0 = std::chrono::steady_clock::now();
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    VSPH_FAIL(argv[0] << ": cannot start (" << std::strerror(errno) << ")");
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    if (keep_fd >= 0) ::fcntl(keep_fd, F_SETFD, 0);  // this copy only: not close-on-exec
    ::execv(args[0], args.data());
    const char msg[] = ": error: cannot execute\n";
    ssize_t n = ::write(STDERR_FILENO, args[0], std::strlen(args[0]));
    n = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
    (void)n;
    ::_exit(127);
  }
  ::close(fds[1]);
  LineScan scan;
  char buf[4096];
  for (;;) {
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    log.write(buf, n);
    log.flush();
    for (ssize_t i = 0; i < n; ++i) {
      // A progress bar redraws with '\r': treat it as a line end for scanning.
      if (buf[i] == '\n' || buf[i] == '\r') {
        scan.line(scan.partial);
        if (echo && buf[i] == '\n') echo(scan.partial);
        scan.partial.clear();
      } else {
        scan.partial += buf[i];
      }
    }
  }
  if (!scan.partial.empty()) {
    scan.line(scan.partial);
    if (echo) echo(scan.partial);
  }
  ::close(fds[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  ChildResult r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(st)) {
    r.exit_code = WEXITSTATUS(st);
  } else if (WIFSIGNALED(st)) {
    r.signal = WTERMSIG(st);
  }
  r.skipped = r.ok() && scan.skipped;
  if (!r.ok()) {
    r.error = !scan.last_error.empty() ? scan.last_error : scan.last_line;
    if (r.signal)
      r.error = fs::path(argv[0]).filename().string() + ": killed by signal " +
                std::to_string(r.signal) + " (" + ::strsignal(r.signal) + ")";
    if (r.error.empty())
      r.error = fs::path(argv[0]).filename().string() + ": exited with status " +
                std::to_string(r.exit_code) + " and printed nothing";
  }
  return r;
}

}  // namespace vsph::pipe
