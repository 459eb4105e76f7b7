// Units at the boundary (case files, CLI, reports); SI inside.
#pragma once
#include <string>
#include <string_view>

namespace vsph::units {

/// A unit: its symbol, physical dimension name and factor to the SI unit of that dimension.
struct Unit {
  std::string symbol;
  std::string dimension;  // "length", "pressure", "time", ...
  double to_si;           // value_si = value * to_si (offset-free units only)
};

/// Looks a unit up by symbol ("mm", "mmHg", "ms", ...); throws vsph::Error if unknown.
const Unit& lookup(std::string_view symbol);

/// True if the symbol names a known unit.
bool known(std::string_view symbol);

/// Converts a value given in `unit` to SI.
double to_si(double value, std::string_view unit);

/// Converts an SI value to `unit`.
double from_si(double value_si, std::string_view unit);

/// Converts between two units of the same dimension; throws if the dimensions differ.
double convert(double value, std::string_view from, std::string_view to);

/// Conventional physical constants used across stages.
inline constexpr double kMmHg = 133.322387415;  // Pa per mmHg (conventional millimetre of mercury)

}  // namespace vsph::units
