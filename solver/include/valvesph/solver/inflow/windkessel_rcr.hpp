// Three-element (RCR) Windkessel outlet (Westerhof et al. 1969; Stergiopulos et al. 1999):
// C dp_c/dt = Q - (p_c - p_v) / R_d, outlet pressure p = p_c + R_p Q.
#pragma once
#include <vector>

namespace vsph::solver::inflow {

struct WindkesselRcr {
  double Rp = 0, C = 0, Rd = 0;  // Pa s/m^3, m^3/Pa, Pa s/m^3
  double pv = 0;                 // venous (distal) pressure, Pa
  double pc = 0;                 // state: capacitor pressure, Pa

  /// Advances pc over dt with the flow Q held constant (exact exponential step).
  void advance(double Q, double dt);
  /// Outlet pressure for flow Q.
  double pressure(double Q) const { return pc + Rp * Q; }
};

/// Splits total resistance and compliance over outlets by area: R_k = R A_tot / A_k (parallel
/// resistances add up to R), C_k = C A_k / A_tot; `proximal` = R_p / (R_p + R_d).
std::vector<WindkesselRcr> split_by_area(const std::vector<double>& areas, double R_total,
                                         double C_total, double proximal, double p0);

}  // namespace vsph::solver::inflow
