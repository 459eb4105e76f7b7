// Tool version and git commit of this build (the manifest's skip rule compares them).
#pragma once
#include <string>

namespace vsph {

/// "0.1.0+g<commit>" (the commit of the source this binary was configured from).
const std::string& tool_version();
/// The full git commit, or "unknown" outside a git checkout.
const std::string& git_commit();

}  // namespace vsph
