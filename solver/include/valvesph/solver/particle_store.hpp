// The solver's particle data: one array per named field (struct of arrays) for all particles of
// all bodies, with a registry (name, unit, components, type) that sorting, output and
// checkpoints loop over. Particles are kept grouped by body: body b owns [begin, end).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "valvesph/core/particles.hpp"

namespace vsph::solver {

/// One registered per-particle field.
struct FieldInfo {
  std::string name;
  std::string unit;     // "" or "1" for dimensionless
  int components = 1;
  bool integer = false;
  std::vector<std::string> bodies;  // bodies whose output carries it (empty: all)
  bool output = true;               // written to particle sets (results, checkpoints always)
};

/// A body: a named, contiguous index range of the store.
struct BodyRange {
  std::string name;
  std::string kind;  // "fluid", "boundary", "elastic_solid", "rigid_body", "chord", ...
  json attributes = json::object();
  size_t begin = 0, end = 0;
  size_t size() const { return end - begin; }
};

class ParticleStore {
 public:
  /// Internal int field holding each particle's body index (-1 marks a particle to delete).
  static constexpr const char* kBodyField = "body_index";

  ParticleStore();

  json attributes = json::object();  // root attributes of the particle set (spacing, openings)

  // ---- fields ----
  /// Registers a real (double) field; re-registering with the same shape is a no-op.
  void add_real(const std::string& name, int components, const std::string& unit,
                std::vector<std::string> bodies = {}, bool output = true);
  void add_int(const std::string& name, int components, const std::string& unit,
               std::vector<std::string> bodies = {}, bool output = true);
  bool has(const std::string& name) const;
  const FieldInfo& info(const std::string& name) const;
  FieldInfo& info(const std::string& name);
  const std::vector<FieldInfo>& fields() const { return info_; }
  /// Raw data (n x components, row-major). Pointers are invalidated by append/reorder.
  double* real(const std::string& name);
  const double* real(const std::string& name) const;
  int32_t* ints(const std::string& name);
  const int32_t* ints(const std::string& name) const;
  std::vector<double>& real_vector(const std::string& name);

  // ---- bodies and particles ----
  size_t size() const { return n_; }
  /// Adds an empty body; returns its index.
  int add_body(const std::string& name, const std::string& kind, json attributes = json::object());
  int body_index(const std::string& name) const;  // -1 if absent
  const BodyRange& body(int b) const { return bodies_[static_cast<size_t>(b)]; }
  BodyRange& body(int b) { return bodies_[static_cast<size_t>(b)]; }
  const BodyRange& body(const std::string& name) const;
  const std::vector<BodyRange>& bodies() const { return bodies_; }
  /// Appends `count` zero-filled particles of body b at the end; returns the first index. If
  /// that breaks the grouping by body, the ranges are stale until the next reorder
  /// (CellGrid::sort does it).
  size_t append(int body, size_t count);
  /// new[i] = old[order[i]] for every field; `order` must list particles grouped by body in
  /// body order (deleted particles left out). Recomputes the body ranges.
  void reorder(const std::vector<uint32_t>& order);
  /// Recomputes body ranges from the body field (the store must already be grouped).
  void update_ranges();

  // ---- conversion to and from the core particle-set schema ----
  /// Every body and field of `set` (integer fields stay integer), in file order.
  static ParticleStore from_set(const ParticleSet& set);
  /// The named fields (empty: every output field; `all` also internal ones) per body.
  ParticleSet to_set(const std::vector<std::string>& names = {}, bool all = false) const;

 private:
  struct Column {
    std::vector<double> real;
    std::vector<int32_t> ints;
  };
  size_t field_index(const std::string& name) const;
  std::vector<FieldInfo> info_;
  std::vector<Column> data_;
  std::vector<BodyRange> bodies_;
  size_t n_ = 0;
};

}  // namespace vsph::solver
