// Small HTML helpers for the self-contained report pages: escaping, base64 data URIs, value
// formatting and the page shell with screen and print styles.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph::reports {

std::string html_escape(const std::string& s);
std::string base64(const std::string& bytes);
/// A value for a table cell: 4 significant digits; lists as "n values, min to max".
std::string format_value(const json& v);
std::string format_number(double v);
/// <table> with a header row; cells are already HTML.
std::string html_table(const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows,
                       const std::string& cls = "");
/// The whole page: title, inline CSS (screen and print), body.
std::string html_page(const std::string& title, const std::string& body);
/// Config JSON with file paths withheld (strings holding a path separator), for display.
json redact_paths(const json& j);

/// Replaces every absolute path in `text`: one under a named folder becomes "name/rest" (the
/// longest folder first), any other "[path withheld]". A path starts with '/' (or a drive
/// letter and '\\') after the start of the text, a space, a quote or one of "([=:,".
std::string withhold_paths(const std::string& text,
                           const std::vector<std::pair<std::filesystem::path, std::string>>& names);

}  // namespace vsph::reports
