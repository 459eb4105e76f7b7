#include "valvesph/solver/particle_store.hpp"

#include <algorithm>

#include "valvesph/core/check.hpp"

namespace vsph::solver {

ParticleStore::ParticleStore() { add_int(kBodyField, 1, "1", {}, false); }

void ParticleStore::add_real(const std::string& name, int components, const std::string& unit,
                             std::vector<std::string> bodies, bool output) {
  for (const FieldInfo& f : info_)
    if (f.name == name) {
      VSPH_CHECK(!f.integer && f.components == components,
                 "field " << name << " registered twice with different shapes");
      return;
    }
  VSPH_CHECK(components >= 1, "field " << name << ": components must be >= 1");
  info_.push_back({name, unit, components, false, std::move(bodies), output});
  Column c;
  c.real.assign(n_ * static_cast<size_t>(components), 0.0);
  data_.push_back(std::move(c));
}

void ParticleStore::add_int(const std::string& name, int components, const std::string& unit,
                            std::vector<std::string> bodies, bool output) {
  for (const FieldInfo& f : info_)
    if (f.name == name) {
      VSPH_CHECK(f.integer && f.components == components,
                 "field " << name << " registered twice with different shapes");
      return;
    }
  info_.push_back({name, unit, components, true, std::move(bodies), output});
  Column c;
  c.ints.assign(n_ * static_cast<size_t>(components), 0);
  data_.push_back(std::move(c));
}

size_t ParticleStore::field_index(const std::string& name) const {
  for (size_t k = 0; k < info_.size(); ++k)
    if (info_[k].name == name) return k;
  VSPH_FAIL("particle field '" << name << "' is not registered");
}

bool ParticleStore::has(const std::string& name) const {
  for (const FieldInfo& f : info_)
    if (f.name == name) return true;
  return false;
}

const FieldInfo& ParticleStore::info(const std::string& name) const {
  return info_[field_index(name)];
}

FieldInfo& ParticleStore::info(const std::string& name) { return info_[field_index(name)]; }

double* ParticleStore::real(const std::string& name) {
  size_t k = field_index(name);
  VSPH_CHECK(!info_[k].integer, "field " << name << " is integer, not real");
  return data_[k].real.data();
}
const double* ParticleStore::real(const std::string& name) const {
  return const_cast<ParticleStore*>(this)->real(name);
}
std::vector<double>& ParticleStore::real_vector(const std::string& name) {
  size_t k = field_index(name);
  VSPH_CHECK(!info_[k].integer, "field " << name << " is integer, not real");
  return data_[k].real;
}
int32_t* ParticleStore::ints(const std::string& name) {
  size_t k = field_index(name);
  VSPH_CHECK(info_[k].integer, "field " << name << " is real, not integer");
  return data_[k].ints.data();
}
const int32_t* ParticleStore::ints(const std::string& name) const {
  return const_cast<ParticleStore*>(this)->ints(name);
}

int ParticleStore::add_body(const std::string& name, const std::string& kind, json attributes) {
  VSPH_CHECK(body_index(name) < 0, "body " << name << " added twice");
  BodyRange b;
  b.name = name;
  b.kind = kind;
  b.attributes = std::move(attributes);
  b.begin = b.end = n_;
  bodies_.push_back(std::move(b));
  return static_cast<int>(bodies_.size()) - 1;
}

int ParticleStore::body_index(const std::string& name) const {
  for (size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_[b].name == name) return static_cast<int>(b);
  return -1;
}

const BodyRange& ParticleStore::body(const std::string& name) const {
  int b = body_index(name);
  VSPH_CHECK(b >= 0, "body '" << name << "' is missing");
  return bodies_[static_cast<size_t>(b)];
}

size_t ParticleStore::append(int body, size_t count) {
  VSPH_CHECK(body >= 0 && body < static_cast<int>(bodies_.size()), "append: no body " << body);
  size_t first = n_;
  n_ += count;
  for (size_t k = 0; k < info_.size(); ++k) {
    size_t c = static_cast<size_t>(info_[k].components);
    if (info_[k].integer)
      data_[k].ints.resize(n_ * c, 0);
    else
      data_[k].real.resize(n_ * c, 0.0);
  }
  int32_t* bi = ints(kBodyField);
  for (size_t i = first; i < n_; ++i) bi[i] = body;
  // Still grouped (appending to the last non-empty body or later): keep the ranges valid.
  if (first == 0 || bi[first - 1] <= body) update_ranges();
  return first;
}

void ParticleStore::reorder(const std::vector<uint32_t>& order) {
  size_t m = order.size();
  for (size_t k = 0; k < info_.size(); ++k) {
    size_t c = static_cast<size_t>(info_[k].components);
    if (info_[k].integer) {
      std::vector<int32_t> out(m * c);
      const int32_t* in = data_[k].ints.data();
#pragma omp parallel for schedule(static) if (m * c >= 65536)
      for (size_t i = 0; i < m; ++i)
        for (size_t d = 0; d < c; ++d) out[i * c + d] = in[order[i] * c + d];
      data_[k].ints.swap(out);
    } else {
      std::vector<double> out(m * c);
      const double* in = data_[k].real.data();
#pragma omp parallel for schedule(static) if (m * c >= 65536)
      for (size_t i = 0; i < m; ++i)
        for (size_t d = 0; d < c; ++d) out[i * c + d] = in[order[i] * c + d];
      data_[k].real.swap(out);
    }
  }
  n_ = m;
  update_ranges();
}

void ParticleStore::update_ranges() {
  const int32_t* bi = ints(kBodyField);
  size_t i = 0;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    bodies_[b].begin = i;
    while (i < n_ && bi[i] == static_cast<int32_t>(b)) ++i;
    bodies_[b].end = i;
  }
  VSPH_CHECK(i == n_, "particle store is not grouped by body (particle " << i << ")");
}

ParticleStore ParticleStore::from_set(const ParticleSet& set) {
  ParticleStore s;
  s.attributes = set.attributes;
  for (const Body& b : set.bodies) {
    b.validate();
    int bi = s.add_body(b.name, b.kind, b.attributes);
    size_t first = s.append(bi, b.count);
    for (const Field& f : b.fields) {
      if (f.name == kBodyField) continue;  // recomputed from the body order
      size_t c = static_cast<size_t>(f.components);
      size_t k;
      if (s.has(f.name)) {
        k = s.field_index(f.name);
        VSPH_CHECK(s.info_[k].integer == f.integer && s.info_[k].components == f.components,
                   "body " << b.name << ": field " << f.name
                           << " has a different shape than in an earlier body");
      } else {
        if (f.integer)
          s.add_int(f.name, f.components, f.unit, {"-"});
        else
          s.add_real(f.name, f.components, f.unit, {"-"});
        k = s.field_index(f.name);
        s.info_[k].bodies.clear();
      }
      s.info_[k].bodies.push_back(b.name);
      for (size_t i = 0; i < b.count * c; ++i) {
        if (f.integer)
          s.data_[k].ints[first * c + i] = f.ints[i];
        else
          s.data_[k].real[first * c + i] = f.real[i];
      }
    }
  }
  s.update_ranges();
  return s;
}

ParticleSet ParticleStore::to_set(const std::vector<std::string>& names, bool all) const {
  ParticleSet set;
  set.attributes = attributes;
  for (const BodyRange& b : bodies_) {
    Body& out = set.add_body(b.name, b.kind, b.size());
    out.attributes = b.attributes;
    for (size_t k = 0; k < info_.size(); ++k) {
      const FieldInfo& f = info_[k];
      bool wanted = names.empty()
                        ? (all || (f.output && f.name != kBodyField))
                        : std::find(names.begin(), names.end(), f.name) != names.end();
      bool in_body = f.bodies.empty() || all ||
                     std::find(f.bodies.begin(), f.bodies.end(), b.name) != f.bodies.end();
      if (!wanted || !in_body) continue;
      Field& o = out.add(f.name, f.components, f.unit, f.integer);
      size_t c = static_cast<size_t>(f.components);
      if (f.integer)
        std::copy(data_[k].ints.begin() + static_cast<long>(b.begin * c),
                  data_[k].ints.begin() + static_cast<long>(b.end * c), o.ints.begin());
      else
        std::copy(data_[k].real.begin() + static_cast<long>(b.begin * c),
                  data_[k].real.begin() + static_cast<long>(b.end * c), o.real.begin());
    }
  }
  return set;
}

}  // namespace vsph::solver
