// Tests that stop a running tool: run a command, and once a file appears send it (or its child
// of a given name) a signal; then wait for it.
#pragma once
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace vsph::testing {

/// The pid of the child of `parent` whose command name is `name`, or -1.
inline pid_t child_named(pid_t parent, const std::string& name) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string line;
    std::getline(in, line);
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && line.substr(open + 1, close - open - 1) == name.substr(0, 15))
      return std::stoi(pid);
  }
  return -1;
}

/// Runs `argv` with stdout and stderr into `log`; once `ready()` is true, sends `sig` to the
/// process (or to its child named `child`, when given) and waits for the process to end.
/// Returns its exit status, or 128 + the signal that ended it; -1 if it ended before `ready()`
/// (nothing was sent).
inline int run_and_signal_when(const std::vector<std::string>& argv,
                               const std::filesystem::path& log, const std::function<bool()>& ready,
                               int sig, const std::string& child = "") {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    FILE* f = std::fopen(log.c_str(), "w");
    ::dup2(::fileno(f), STDOUT_FILENO);
    ::dup2(::fileno(f), STDERR_FILENO);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  bool sent = false;
  int st = 0;
  while (::waitpid(pid, &st, sent ? 0 : WNOHANG) != pid) {
    if (ready()) {
      const pid_t target = child.empty() ? pid : child_named(pid, child);
      if (target > 0) sent = ::kill(target, sig) == 0;
    }
    if (!sent) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!sent) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/// True once `file` was written a second time (atomic writes: a new inode each time), e.g. a
/// checkpoint rewritten after the one a run starts with.
inline std::function<bool()> rewritten(const std::filesystem::path& file) {
  return [file, first = ino_t(0)]() mutable {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) return false;
    if (first == 0) first = st.st_ino;
    return st.st_ino != first;
  };
}

}  // namespace vsph::testing
