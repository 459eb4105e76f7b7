// Time series written to curves.csv: first column time_s, one column per series, headers
// "name [unit]", empty cells where a series has no value at a time.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vsph::metrics {

class Curves {
 public:
  explicit Curves(std::vector<double> times) : times_(std::move(times)) {}
  /// Sets the value of series `name` at step k (NaN leaves the cell empty).
  void set(const std::string& name, const std::string& unit, size_t k, double value);
  /// The series values (NaN where unset); throws if unknown.
  const std::vector<double>& series(const std::string& name) const;
  bool has(const std::string& name) const;
  std::string csv() const;
  void write(const std::filesystem::path& file) const;

 private:
  struct Column {
    std::string name, unit;
    std::vector<double> v;
  };
  std::vector<double> times_;
  std::vector<Column> cols_;
};

}  // namespace vsph::metrics
