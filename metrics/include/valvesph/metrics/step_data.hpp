// Read access to a solver results file for the metrics: saved times, per-step scalars
// (transvalvular pressure, flows, valve angles...), which bodies and fields exist, steps.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/results.hpp"
#include "valvesph/metrics/stress.hpp"

namespace vsph::metrics {

class ResultsData {
 public:
  explicit ResultsData(const std::filesystem::path& file);
  const std::vector<double>& times() const { return reader_.times(); }
  size_t steps() const { return reader_.steps(); }
  /// Step k's scalars (group attribute "scalars", JSON); an empty object if none.
  const json& scalars(size_t k) const { return scalars_.at(k); }
  /// Scalar `name` of every step; throws naming the scalar if a step lacks it.
  std::vector<double> scalar_series(const std::string& name) const;
  bool has_scalar(const std::string& name) const;
  /// Root attributes of the first step (spacing, openings, valve_axis...).
  const json& attributes() const { return attributes_; }
  bool has_body(const std::string& body) const;
  bool has_field(const std::string& body, const std::string& field) const;
  /// Throws "results.h5: body B has no field F (needed for WHAT)" when absent.
  void require(const std::string& body, const std::vector<std::string>& fields,
               const std::string& what) const;
  ParticleSet step(size_t k, const std::vector<std::string>& fields = {}) const {
    return reader_.step(k, fields);
  }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  ResultsReader reader_;
  std::vector<json> scalars_;
  json attributes_ = json::object();
  std::vector<std::pair<std::string, std::vector<std::string>>> fields_;  // step 0
};

/// A 3-component field as vectors.
std::vector<Vec3> vec3s(const Field& f);
/// A 1-component field as doubles (integers converted).
std::vector<double> reals(const Field& f);
/// A 1-component integer field (zeros of `n` when the body lacks it).
std::vector<int> ints_or_zero(const Body& b, const std::string& name);

}  // namespace vsph::metrics
