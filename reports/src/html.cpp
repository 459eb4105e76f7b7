#include "valvesph/reports/html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "valvesph/reports/svg_plot.hpp"

namespace vsph::reports {

std::string html_escape(const std::string& s) { return xml_escape(s); }

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                 (static_cast<unsigned char>(in[i + 1]) << 8) |
                 static_cast<unsigned char>(in[i + 2]);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string format_value(const json& v) {
  if (v.is_null()) return "&mdash;";
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_array()) {
    std::vector<double> x;
    for (const auto& e : v)
      if (e.is_number()) x.push_back(e.get<double>());
    if (v.size() <= 6) {
      std::string s = "[";
      for (size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + (v[i].is_number() ? format_number(v[i].get<double>()) : "null");
      return s + "]";
    }
    if (x.empty()) return std::to_string(v.size()) + " values, none numeric";
    auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return std::to_string(v.size()) + " values, " + format_number(*lo) + " to " +
           format_number(*hi);
  }
  return html_escape(v.dump());
}

std::string html_table(const std::vector<std::string>& head,
                       const std::vector<std::vector<std::string>>& rows, const std::string& cls) {
  std::string s = "<table" + (cls.empty() ? "" : " class=\"" + cls + "\"") + "><thead><tr>";
  for (const auto& h : head) s += "<th>" + h + "</th>";
  s += "</tr></thead><tbody>";
  for (const auto& r : rows) {
    s += "<tr>";
    for (const auto& c : r) s += "<td>" + c + "</td>";
    s += "</tr>";
  }
  return s + "</tbody></table>";
}

std::string html_page(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" +
         html_escape(title) +
         "</title><style>"
         "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:24px auto;max-width:1100px;"
         "color:#1a1a1a;font-size:14px;line-height:1.4}"
         "h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;border-bottom:2px solid #0072B2;"
         "padding-bottom:2px;margin-top:28px}h3{font-size:15px}"
         "table{border-collapse:collapse;margin:8px 0;width:100%}"
         "th,td{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}"
         "th{background:#eef3f8}td.num{text-align:right;font-variant-numeric:tabular-nums}"
         "table.findings td:first-child{width:22%}.window-note{font-size:15px}"
         "tr.flag td{background:#fde8e4}.flagmark{color:#b00020;font-weight:bold}"
         ".missing{color:#8a5a00}.note{color:#555;font-size:12px}"
         ".header td{border:none;padding:1px 12px 1px 0}.figs{display:flex;flex-wrap:wrap;gap:12px}"
         "figure{margin:0;page-break-inside:avoid;break-inside:avoid}"
         "figcaption{font-size:12px;color:#444;max-width:800px}"
         "img{max-width:100%;height:auto;border:1px solid #ddd}svg{max-width:100%;height:auto}"
         "pre{background:#f6f6f6;padding:8px;overflow-x:auto;font-size:11px;white-space:pre-wrap}"
         "code{font-size:12px;word-break:break-all}"
         "@media print{body{margin:0;max-width:none;font-size:11px}h2{page-break-after:avoid}"
         "table,figure,svg,img{page-break-inside:avoid;break-inside:avoid}"
         "details{display:block}details>summary{list-style:none}"
         "a{color:inherit;text-decoration:none}@page{size:A4;margin:12mm}"
         ".details{break-before:page}.findings img{max-height:85mm;width:auto}"
         ".findings figcaption{font-size:9px}"
         "table.findings td,table.findings th{padding:2px 4px}}"
         "</style></head><body>\n" +
         body + "\n</body></html>\n";
}

json redact_paths(const json& j) {
  if (j.is_object()) {
    json o = json::object();
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = redact_paths(it.value());
    return o;
  }
  if (j.is_array()) {
    json a = json::array();
    for (const auto& e : j) a.push_back(redact_paths(e));
    return a;
  }
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s.find('/') != std::string::npos || s.find('\\') != std::string::npos)
      return "[path withheld]";
  }
  return j;
}

namespace {

bool path_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '\\' || c == '.' ||
         c == '_' || c == '-' || c == '+' || c == '~' || c == '%' || c == '@';
}

bool path_start(const std::string& t, size_t i) {
  const bool after = i == 0 || std::string(" \t\n\"'([=:,;>").find(t[i - 1]) != std::string::npos;
  if (!after) return false;
  if (t[i] == '/')  // "/x...": not "/ ", "/>" nor the "//" of a URL
    return i + 1 < t.size() && path_char(t[i + 1]) && t[i + 1] != '/';
  return i + 2 < t.size() && std::isalpha(static_cast<unsigned char>(t[i])) && t[i + 1] == ':' &&
         t[i + 2] == '\\';
}

}  // namespace

std::string withhold_paths(
    const std::string& text,
    const std::vector<std::pair<std::filesystem::path, std::string>>& names) {
  std::vector<std::pair<std::string, std::string>> roots;
  for (const auto& [dir, name] : names)
    if (!dir.empty() && dir.is_absolute()) roots.push_back({dir.lexically_normal().string(), name});
  std::sort(roots.begin(), roots.end(),
            [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    if (!path_start(text, i)) {
      out += text[i++];
      continue;
    }
    size_t j = i;
    while (j < text.size() && path_char(text[j])) ++j;
    std::string p = text.substr(i, j - i);
    // Trailing punctuation of a sentence is not part of the path.
    while (!p.empty() && (p.back() == '.' || p.back() == ',')) p.pop_back(), --j;
    std::string shown = "[path withheld]";
    for (const auto& [root, name] : roots)
      if (p == root || (p.size() > root.size() && p.compare(0, root.size(), root) == 0 &&
                        p[root.size()] == '/')) {
        shown = name + p.substr(root.size());
        break;
      }
    out += shown;
    i = j;
  }
  return out;
}

}  // namespace vsph::reports
