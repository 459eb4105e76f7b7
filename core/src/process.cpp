#include "valvesph/core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"

namespace vsph {

namespace {

using Clock = std::chrono::steady_clock;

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

// Milliseconds to the deadline for poll(): -1 (wait for ever) without one, at least 0.
int ms_left(int timeout_s, Clock::time_point deadline) {
  if (timeout_s <= 0) return -1;
  auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, ms.count()));
}

// The child's exit status once it has ended, waiting for it up to the deadline (for ever
// without one); false when the deadline passed first.
bool reap(pid_t pid, int timeout_s, Clock::time_point deadline, int& st) {
  for (;;) {
    pid_t r = ::waitpid(pid, &st, timeout_s > 0 ? WNOHANG : 0);
    if (r == pid) return true;
    if (r < 0 && errno != EINTR) return true;
    if (timeout_s > 0 && Clock::now() > deadline) return false;
    if (timeout_s > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const fs::path& log_file,
                          const ProcessOptions& opt) {
  VSPH_CHECK(!argv.empty(), "run_process: no command");
  std::ofstream log(log_file, opt.append_log ? std::ios::app : std::ios::trunc);
  VSPH_CHECK(log, log_file.string() << ": cannot write the log of " << argv[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // Stages' OpenMP threads sleep at barriers instead of spinning (unless the user chose):
  // on a machine shared with other jobs a spinning thread takes the core its partner needs
  // (2 mm aortic arch on a loaded 2-core machine: 44 s -> 21 s wall, 20.6 -> 6.5 s CPU).
  ::setenv("OMP_WAIT_POLICY", "passive", 0);
  int fds[2];
  VSPH_CHECK(::pipe2(fds, O_CLOEXEC) == 0, "pipe: " << std::strerror(errno));
  auto t0 = Clock::now();
  auto deadline = t0 + std::chrono::seconds(opt.timeout_s);
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    VSPH_FAIL(argv[0] << ": cannot start (" << std::strerror(errno) << ")");
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (opt.timeout_s > 0) ::setpgid(0, 0);  // its own group, killed whole past the deadline
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    if (opt.keep_fd >= 0) ::fcntl(opt.keep_fd, F_SETFD, 0);  // this copy only: not close-on-exec
    ::execv(args[0], args.data());
    const char msg[] = ": error: cannot execute\n";
    ssize_t n = ::write(STDERR_FILENO, args[0], std::strlen(args[0]));
    n = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
    (void)n;
    ::_exit(127);
  }
  if (opt.timeout_s > 0) ::setpgid(pid, pid);
  ::close(fds[1]);
  LineScan scan;
  char buf[4096];
  bool forwarded = false;
  for (;;) {
    pollfd pfd{fds[0], POLLIN, 0};
    int wait_ms = ms_left(opt.timeout_s, deadline);
    if (wait_ms < 0 || wait_ms > 200) wait_ms = 200;  // a stop between two polls is seen soon
    int ready = ::poll(&pfd, 1, wait_ms);
    // A stop asked of the caller (its StopRequest, interrupt.hpp) is passed on to the child,
    // which may have it already (a signal to the whole group): a stage saves what it can.
    if (!forwarded && stop_signal()) forwarded = ::kill(pid, stop_signal()) == 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0 && (opt.timeout_s <= 0 || Clock::now() < deadline)) continue;
    if (ready == 0) break;  // the deadline: the child is reaped or killed below
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    log.write(buf, n);
    log.flush();
    for (ssize_t i = 0; i < n; ++i) {
      // A progress bar redraws with '\r': treat it as a line end for scanning.
      if (buf[i] == '\n' || buf[i] == '\r') {
        scan.line(scan.partial);
        if (opt.echo && buf[i] == '\n') opt.echo(scan.partial);
        scan.partial.clear();
      } else {
        scan.partial += buf[i];
      }
    }
  }
  if (!scan.partial.empty()) {
    scan.line(scan.partial);
    if (opt.echo) opt.echo(scan.partial);
  }
  ::close(fds[0]);
  int st = 0;
  ProcessResult r;
  if (!reap(pid, opt.timeout_s, deadline, st)) {
    r.timed_out = true;
    ::kill(-pid, SIGKILL);
    reap(pid, 0, deadline, st);
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (WIFEXITED(st)) {
    r.exit_code = WEXITSTATUS(st);
  } else if (WIFSIGNALED(st)) {
    r.signal = WTERMSIG(st);
  }
  r.skipped = r.ok() && scan.skipped;
  if (!r.ok()) {
    const std::string name = fs::path(argv[0]).filename().string();
    r.error = !scan.last_error.empty() ? scan.last_error : scan.last_line;
    if (r.signal)
      r.error = name + ": killed by signal " + std::to_string(r.signal) + " (" +
                ::strsignal(r.signal) + ")";
    if (r.timed_out) r.error = name + ": ran past " + std::to_string(opt.timeout_s) + " s";
    if (r.error.empty())
      r.error =
          name + ": exited with status " + std::to_string(r.exit_code) + " and printed nothing";
  }
  return r;
}

bool process_alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), {});
  auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() || text[close + 2] != 'Z';
}

fs::path find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

fs::path executable_dir() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p.parent_path();
}

}  // namespace vsph
