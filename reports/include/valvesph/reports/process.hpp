// Running a helper program (the VTK renderer, under xvfb-run when there is no display).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::reports {

/// Runs argv[0] (searched in PATH) with stdout and stderr appended to `log`; returns its exit
/// status, or -1 when it ran past `timeout_s` (its process group is then killed), or 127 when
/// it could not be started.
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& log,
                int timeout_s);

/// The full path of `name` in PATH, or empty.
std::filesystem::path find_in_path(const std::string& name);

/// The folder of the running executable (/proc/self/exe).
std::filesystem::path executable_dir();

}  // namespace vsph::reports
