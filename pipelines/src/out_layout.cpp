#include "valvesph/pipelines/out_layout.hpp"

#include <strings.h>

#include "valvesph/core/check.hpp"

namespace vsph::pipe {

const std::vector<std::pair<std::string, std::string>>& reserved_out_names() {
  static const std::vector<std::pair<std::string, std::string>> names{
      {kCohortFolder, "the cohort tables"}, {kLogsFolder, "the cohort step's logs"}};
  return names;
}

void check_case_id(const std::string& id, const fs::path& case_file) {
  for (const auto& [name, holds] : reserved_out_names())
    VSPH_CHECK(::strcasecmp(id.c_str(), name.c_str()) != 0,
               case_file.string() << ": id: '" << id << "' is reserved (OUT/" << name << "/ holds "
                                  << holds << "); choose another case id");
}

}  // namespace vsph::pipe
