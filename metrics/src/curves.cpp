#include "valvesph/metrics/curves.hpp"

#include <cmath>
#include <limits>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/csv.hpp"

namespace vsph::metrics {

void Curves::set(const std::string& name, const std::string& unit, size_t k, double value) {
  VSPH_CHECK(k < times_.size(), "curve " << name << ": step " << k << " out of range");
  for (Column& c : cols_)
    if (c.name == name) {
      c.v[k] = value;
      return;
    }
  cols_.push_back({name, unit, std::vector<double>(times_.size(), std::nan(""))});
  cols_.back().v[k] = value;
}

bool Curves::has(const std::string& name) const {
  for (const Column& c : cols_)
    if (c.name == name) return true;
  return false;
}

const std::vector<double>& Curves::series(const std::string& name) const {
  for (const Column& c : cols_)
    if (c.name == name) return c.v;
  VSPH_FAIL("curve " << name << " does not exist");
}

std::string Curves::csv() const {
  std::vector<std::string> cells{"time_s"};
  for (const Column& c : cols_) cells.push_back(c.name + " [" + c.unit + "]");
  std::string out = csv_line(cells) + "\n";
  for (size_t k = 0; k < times_.size(); ++k) {
    cells = {csv_number(times_[k])};
    for (const Column& c : cols_) cells.push_back(std::isfinite(c.v[k]) ? csv_number(c.v[k]) : "");
    out += csv_line(cells) + "\n";
  }
  return out;
}

void Curves::write(const std::filesystem::path& file) const { write_file_atomic(file, csv()); }

}  // namespace vsph::metrics
