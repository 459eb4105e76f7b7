#include "valvesph/metrics/step_data.hpp"

#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/particles.hpp"

namespace vsph::metrics {

ResultsData::ResultsData(const std::filesystem::path& file) : file_(file), reader_(file) {
  VSPH_CHECK(reader_.steps() > 0, file.string() << ": no output steps");
  h5::Handle f = h5::open_file(file);
  for (size_t k = 0; k < reader_.steps(); ++k) {
    scalars_.push_back(reader_.scalars(k));
    if (k == 0) {
      h5::Handle g = h5::open_group(f.id(), step_group(k));
      attributes_ = read_set_attributes(g.id(), file.string() + ": " + step_group(k));
      for (const std::string& body : h5::list(g.id())) {
        h5::Handle b = h5::open_group(g.id(), body);
        fields_.emplace_back(body, h5::list(b.id()));
      }
    }
  }
}

bool ResultsData::has_scalar(const std::string& name) const {
  for (const json& s : scalars_)
    if (!s.contains(name)) return false;
  return true;
}

std::vector<double> ResultsData::scalar_series(const std::string& name) const {
  std::vector<double> v;
  for (size_t k = 0; k < scalars_.size(); ++k) {
    VSPH_CHECK(scalars_[k].contains(name) && scalars_[k][name].is_number(),
               file_.filename().string() << ": step " << k << " has no scalar " << name);
    v.push_back(scalars_[k][name].get<double>());
  }
  return v;
}

bool ResultsData::has_body(const std::string& body) const {
  for (const auto& [b, f] : fields_)
    if (b == body) return true;
  return false;
}

bool ResultsData::has_field(const std::string& body, const std::string& field) const {
  for (const auto& [b, fs] : fields_)
    if (b == body)
      for (const std::string& f : fs)
        if (f == field) return true;
  return false;
}

void ResultsData::require(const std::string& body, const std::vector<std::string>& fields,
                          const std::string& what) const {
  VSPH_CHECK(has_body(body), file_.filename().string()
                                 << " has no body " << body << " (needed for " << what << ")");
  for (const std::string& f : fields)
    VSPH_CHECK(has_field(body, f), file_.filename().string()
                                       << ": body " << body << " has no field " << f
                                       << " (needed for " << what << ")");
}

std::vector<Vec3> vec3s(const Field& f) {
  VSPH_CHECK(f.components == 3 && !f.integer, "field " << f.name << " is not a real 3-vector");
  std::vector<Vec3> v(f.count());
  for (size_t i = 0; i < v.size(); ++i)
    v[i] = Vec3(f.real[3 * i], f.real[3 * i + 1], f.real[3 * i + 2]);
  return v;
}

std::vector<double> reals(const Field& f) {
  VSPH_CHECK(f.components == 1, "field " << f.name << " is not a scalar field");
  if (!f.integer) return f.real;
  return std::vector<double>(f.ints.begin(), f.ints.end());
}

std::vector<int> ints_or_zero(const Body& b, const std::string& name) {
  if (!b.has(name)) return std::vector<int>(b.count, 0);
  const Field& f = b.at(name);
  if (f.integer) return std::vector<int>(f.ints.begin(), f.ints.end());
  std::vector<int> v;
  for (double x : f.real) v.push_back(static_cast<int>(x));
  return v;
}

}  // namespace vsph::metrics
