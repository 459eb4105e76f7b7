#include "valvesph/metrics/metric_sheet.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::metrics {

json Metric::to_json() const {
  json j;
  j["name"] = name;
  j["group"] = group;
  // Non-finite numbers (e.g. ECAP where TAWSS is 0) have no JSON form: written as null.
  j["value"] = value.is_number() && !std::isfinite(value.get<double>()) ? json() : value;
  j["unit"] = unit;
  j["definition"] = definition;
  j["time_s"] = time ? json(*time) : json();
  if (window) j["window_s"] = {window->first, window->second};
  j["status"] = status;
  if (status != "ok") j["reason"] = reason;
  if (!region.empty()) j["region"] = region;
  return j;
}

Metric declare(std::string name, std::string group, std::string unit, std::string definition) {
  Metric m;
  m.name = std::move(name);
  m.group = std::move(group);
  m.unit = std::move(unit);
  m.definition = std::move(definition);
  return m;
}

void MetricSheet::add(Metric m) {
  VSPH_CHECK(!find(m.name), "metric " << m.name << " recorded twice");
  metrics_.push_back(std::move(m));
}

void MetricSheet::fail(const std::vector<Metric>& expected, const std::string& reason) {
  std::string names;
  for (const Metric& e : expected) {
    if (find(e.name)) continue;
    Metric m = e;
    m.value = json();
    m.time.reset();
    m.status = "not_computed";
    m.reason = m.name + ": " + reason;
    names += (names.empty() ? "" : ", ") + m.name;
    metrics_.push_back(std::move(m));
  }
  if (!names.empty()) log::warn() << "not computed: " << names << ": " << reason;
}

void MetricSheet::attempt(const std::vector<Metric>& expected,
                          const std::function<std::vector<Metric>()>& compute) {
  std::vector<Metric> done;
  try {
    done = compute();
  } catch (const Error& e) {
    fail(expected, e.what());
    return;
  }
  for (Metric& m : done) add(std::move(m));
}

size_t MetricSheet::ok_count() const {
  size_t n = 0;
  for (const Metric& m : metrics_) n += m.status == "ok";
  return n;
}

size_t MetricSheet::missing_count() const { return metrics_.size() - ok_count(); }

const Metric* MetricSheet::find(const std::string& name) const {
  for (const Metric& m : metrics_)
    if (m.name == name) return &m;
  return nullptr;
}

json MetricSheet::to_json(const std::string& case_id, const std::string& scenario) const {
  json list = json::array();
  for (const Metric& m : metrics_) list.push_back(m.to_json());
  return {{"case_id", case_id}, {"scenario", scenario}, {"metrics", list}};
}

}  // namespace vsph::metrics
