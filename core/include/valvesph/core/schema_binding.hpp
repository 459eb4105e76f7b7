// Parameters declared once and bound to the struct field that holds them: the declaration
// (name, unit, default, range, doc) goes into the schema, and read() copies each bound value
// into its field (numbers in SI), so no hand copy `o.x = c.si("x")` can drift from it.
#pragma once
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"

namespace vsph {

/// `field` is a data member pointer (&T::x) or a callable returning a reference to the field.
template <class T>
class Binding {
 public:
  explicit Binding(std::string doc) : schema_(Schema::make(std::move(doc))) {}
  /// Binds parameters of an existing schema (one section whose keys fill several structs).
  explicit Binding(std::shared_ptr<Schema> schema) : schema_(std::move(schema)) {}

  template <class F>
  Binding& number(const std::string& name, std::string unit, double def, std::optional<double> min,
                  std::optional<double> max, std::string doc, F field) {
    schema_->number(name, std::move(unit), def, min, max, std::move(doc));
    return bind(
        name, [name, field](const Config& c, T& t) { std::invoke(field, t) = c.si(name); },
        [name, field](const Config& c, T& t) {
          const double a = std::invoke(field, t), b = c.si(name);
          return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
        });
  }
  template <class F>
  Binding& integer(const std::string& name, long long def, std::optional<double> min,
                   std::optional<double> max, std::string doc, F field) {
    schema_->integer(name, def, min, max, std::move(doc));
    return bind(
        name, [name, field](const Config& c, T& t) { std::invoke(field, t) = c.integer(name); },
        [name, field](const Config& c, T& t) { return std::invoke(field, t) == c.integer(name); });
  }
  template <class F>
  Binding& boolean(const std::string& name, bool def, std::string doc, F field) {
    schema_->boolean(name, def, std::move(doc));
    return bind(
        name, [name, field](const Config& c, T& t) { std::invoke(field, t) = c.boolean(name); },
        [name, field](const Config& c, T& t) { return std::invoke(field, t) == c.boolean(name); });
  }
  template <class F>
  Binding& string(const std::string& name, std::string def, std::string doc,
                  std::vector<std::string> choices, F field) {
    schema_->string(name, std::move(def), std::move(doc), std::move(choices));
    return bind(
        name, [name, field](const Config& c, T& t) { std::invoke(field, t) = c.string(name); },
        [name, field](const Config& c, T& t) { return std::invoke(field, t) == c.string(name); });
  }
  /// For parameters the owner reads itself (files, values derived from several keys).
  Schema& schema() { return *schema_; }
  std::shared_ptr<Schema> shared() const { return schema_; }

  /// Copies every bound parameter of `c` (loaded with this schema) into `t`.
  void read(const Config& c, T& t) const {
    for (const Bound& b : bound_) b.read(c, t);
  }
  /// Names of the bound parameters whose field in `t` differs from the declared default.
  std::vector<std::string> differing_defaults(const T& t) const {
    const Config defaults = schema_->load(json::object(), "defaults");
    std::vector<std::string> names;
    for (const Bound& b : bound_) {
      T copy = t;
      if (!b.equal(defaults, copy)) names.push_back(b.name);
    }
    return names;
  }

 private:
  struct Bound {
    std::string name;
    std::function<void(const Config&, T&)> read;
    std::function<bool(const Config&, T&)> equal;
  };
  Binding& bind(const std::string& name, std::function<void(const Config&, T&)> read,
                std::function<bool(const Config&, T&)> equal) {
    bound_.push_back({name, std::move(read), std::move(equal)});
    return *this;
  }
  std::shared_ptr<Schema> schema_;
  std::vector<Bound> bound_;
};

}  // namespace vsph
