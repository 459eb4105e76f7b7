#include "valvesph/reports/metrics_data.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

namespace vsph::reports {

const Metric* MetricsFile::find(const std::string& name) const {
  for (const auto& m : metrics)
    if (m.name == name) return &m;
  return nullptr;
}

namespace {

std::string text_key(const json& j, const std::string& key, const std::string& where) {
  VSPH_CHECK(j.contains(key) && j[key].is_string(), where << ": " << key << ": required string");
  return j[key].get<std::string>();
}

std::string optional_text(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || j[key].is_null()) return "";
  VSPH_CHECK(j[key].is_string(), where << ": " << key << ": expected a string");
  return j[key].get<std::string>();
}

Metric read_metric(const json& j, const std::string& where) {
  VSPH_CHECK(j.is_object(), where << ": expected an object");
  Metric m;
  m.name = text_key(j, "name", where);
  const std::string w = where + " (" + m.name + ")";
  m.group = j.contains("group") && j["group"].is_string() ? j["group"].get<std::string>() : "";
  m.unit = text_key(j, "unit", w);
  m.definition = optional_text(j, "definition", w);
  m.status = text_key(j, "status", w);
  VSPH_CHECK(m.status == "ok" || m.status == "not_computed",
             w << ": status: '" << m.status << "' is not ok or not_computed");
  VSPH_CHECK(j.contains("value"), w << ": value: required (number, list or null)");
  m.value = j["value"];
  bool list_ok = m.value.is_array();
  if (list_ok)
    for (const auto& v : m.value) list_ok = list_ok && (v.is_number() || v.is_null());
  VSPH_CHECK(m.value.is_number() || m.value.is_null() || list_ok,
             w << ": value: expected a number, a list of numbers or null");
  if (m.status == "ok") VSPH_CHECK(!m.value.is_null(), w << ": value: null although status is ok");
  if (m.status == "not_computed") m.reason = optional_text(j, "reason", w);
  if (j.contains("time_s") && !j["time_s"].is_null()) {
    VSPH_CHECK(j["time_s"].is_number(), w << ": time_s: expected a number or null");
    m.time_s = j["time_s"].get<double>();
  }
  if (j.contains("region") && j["region"].is_string()) m.region = j["region"].get<std::string>();
  if (j.contains("window_s") && !j["window_s"].is_null()) {
    const json& w = j["window_s"];
    VSPH_CHECK(w.is_array() && w.size() == 2 && w[0].is_number() && w[1].is_number(),
               where << ": window_s: expected [t0, t1]");
    m.window_s = std::make_pair(w[0].get<double>(), w[1].get<double>());
  }
  return m;
}

MetricsFile metrics_from(const json& j, const std::string& f) {
  VSPH_CHECK(j.is_object(), f << ": expected a JSON object");
  MetricsFile mf;
  mf.case_id = text_key(j, "case_id", f);
  mf.scenario = text_key(j, "scenario", f);
  VSPH_CHECK(j.contains("metrics") && j["metrics"].is_array(), f << ": metrics: required list");
  for (size_t i = 0; i < j["metrics"].size(); ++i) {
    Metric m = read_metric(j["metrics"][i], f + ": metrics[" + std::to_string(i) + "]");
    VSPH_CHECK(!mf.find(m.name), f << ": metrics[" << i << "]: name '" << m.name << "' repeated");
    mf.metrics.push_back(std::move(m));
  }
  return mf;
}

}  // namespace

MetricsFile read_metrics_file(const fs::path& path) {
  const std::string f = path.string();
  return read_json_file(f, [&f](const json& j) { return metrics_from(j, f); });
}

std::pair<std::string, std::string> split_header(const std::string& header) {
  auto open = header.rfind('[');
  if (open == std::string::npos || header.back() != ']') return {header, ""};
  std::string name = header.substr(0, open);
  while (!name.empty() && name.back() == ' ') name.pop_back();
  return {name, header.substr(open + 1, header.size() - open - 2)};
}

Curves read_curves_file(const fs::path& path) {
  const std::string f = path.string();
  std::ifstream in(path, std::ios::binary);
  VSPH_CHECK(in.good(), f << ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  auto rows = parse_csv(ss.str(), f);
  VSPH_CHECK(!rows.empty(), f << ": empty file (expected a header line)");
  const auto& head = rows[0];
  VSPH_CHECK(split_header(head[0]).first == "time_s",
             f << ": first column is '" << head[0] << "', expected time_s");
  Curves c;
  for (size_t k = 1; k < head.size(); ++k) {
    auto [name, unit] = split_header(head[k]);
    VSPH_CHECK(!name.empty(), f << ": column " << k + 1 << ": empty header");
    c.series.push_back({name, unit, {}});
  }
  for (size_t r = 1; r < rows.size(); ++r) {
    VSPH_CHECK(rows[r].size() == head.size(), f << ": line " << r + 1 << ": " << rows[r].size()
                                                << " cells, header has " << head.size());
    for (size_t k = 0; k < head.size(); ++k) {
      const std::string& cell = rows[r][k];
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cell.empty()) {
        size_t used = 0;
        try {
          v = std::stod(cell, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        VSPH_CHECK(used == cell.size(), f << ": line " << r + 1 << ", column " << head[k] << ": '"
                                          << cell << "' is not a number");
      }
      VSPH_CHECK(k > 0 || !std::isnan(v), f << ": line " << r + 1 << ": time_s is empty");
      (k == 0 ? c.time_s : c.series[k - 1].values).push_back(v);
    }
  }
  return c;
}

}  // namespace vsph::reports
