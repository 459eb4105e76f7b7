#include "valvesph/core/units.hpp"

#include <array>

#include "valvesph/core/check.hpp"

namespace vsph::units {
namespace {

const std::array<Unit, 40>& table() {
  static const std::array<Unit, 40> t{{
      {"1", "dimensionless", 1.0},
      {"%", "dimensionless", 0.01},
      {"m", "length", 1.0},
      {"cm", "length", 1e-2},
      {"mm", "length", 1e-3},
      {"um", "length", 1e-6},
      {"m^2", "area", 1.0},
      {"cm^2", "area", 1e-4},
      {"mm^2", "area", 1e-6},
      {"m^3", "volume", 1.0},
      {"cm^3", "volume", 1e-6},
      {"mm^3", "volume", 1e-9},
      {"mL", "volume", 1e-6},
      {"s", "time", 1.0},
      {"ms", "time", 1e-3},
      {"Hz", "frequency", 1.0},
      {"Pa", "pressure", 1.0},
      {"kPa", "pressure", 1e3},
      {"MPa", "pressure", 1e6},
      {"mmHg", "pressure", kMmHg},
      {"m/s", "velocity", 1.0},
      {"cm/s", "velocity", 1e-2},
      {"mm/s", "velocity", 1e-3},
      {"m/s^2", "acceleration", 1.0},
      {"m^3/s", "flow rate", 1.0},
      {"mL/s", "flow rate", 1e-6},
      {"L/min", "flow rate", 1e-3 / 60.0},
      {"kg", "mass", 1.0},
      {"g", "mass", 1e-3},
      {"kg/m^3", "density", 1.0},
      {"g/cm^3", "density", 1e3},
      {"Pa s", "dynamic viscosity", 1.0},
      {"mPa s", "dynamic viscosity", 1e-3},
      {"N/m", "stiffness", 1.0},
      {"Pa s/m^3", "hydraulic resistance", 1.0},
      {"m^3/Pa", "compliance", 1.0},
      {"N", "force", 1.0},
      {"rad", "angle", 1.0},
      {"deg", "angle", 3.14159265358979323846 / 180.0},
      {"GB", "memory", 1e9},  // bytes
  }};
  return t;
}

}  // namespace

const Unit& lookup(std::string_view symbol) {
  for (const Unit& u : table())
    if (u.symbol == symbol) return u;
  VSPH_FAIL("unknown unit '" << symbol << "'");
}

bool known(std::string_view symbol) {
  for (const Unit& u : table())
    if (u.symbol == symbol) return true;
  return false;
}

double to_si(double value, std::string_view unit) { return value * lookup(unit).to_si; }

double from_si(double value_si, std::string_view unit) { return value_si / lookup(unit).to_si; }

double convert(double value, std::string_view from, std::string_view to) {
  const Unit& a = lookup(from);
  const Unit& b = lookup(to);
  VSPH_CHECK(a.dimension == b.dimension, "cannot convert " << a.symbol << " (" << a.dimension
                                                           << ") to " << b.symbol << " ("
                                                           << b.dimension << ")");
  return value * a.to_si / b.to_si;
}

}  // namespace vsph::units
