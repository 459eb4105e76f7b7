// What the driver writes under an output folder OUT: a folder OUT/<case_id>/ per case, plus its
// own OUT/cohort/ (the cohort tables) and OUT/logs/ (the cohort step's logs). A case id may not
// take one of the driver's own names, or that case and the driver would share a folder.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::pipe {

namespace fs = std::filesystem;

inline constexpr const char* kCohortFolder = "cohort";
inline constexpr const char* kLogsFolder = "logs";

/// The names the driver itself uses directly under OUT, with what each holds.
const std::vector<std::pair<std::string, std::string>>& reserved_out_names();

/// Throws "<case_file>: id: 'cohort' is reserved ..." when `id` is one of those names (compared
/// ignoring case, for case-insensitive file systems).
void check_case_id(const std::string& id, const fs::path& case_file);

}  // namespace vsph::pipe
