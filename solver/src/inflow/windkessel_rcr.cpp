#include "valvesph/solver/inflow/windkessel_rcr.hpp"

#include <cmath>

#include "valvesph/core/check.hpp"

namespace vsph::solver::inflow {

void WindkesselRcr::advance(double Q, double dt) {
  // pc -> pv + Q Rd with time constant Rd C.
  const double target = pv + Q * Rd;
  if (Rd * C <= 0.0) {
    pc = target;
    return;
  }
  pc = target + (pc - target) * std::exp(-dt / (Rd * C));
}

std::vector<WindkesselRcr> split_by_area(const std::vector<double>& areas, double R_total,
                                         double C_total, double proximal, double p0) {
  double A = 0;
  for (double a : areas) {
    VSPH_CHECK(a > 0, "Windkessel: outlet area " << a << " m^2 must be positive");
    A += a;
  }
  VSPH_CHECK(proximal >= 0 && proximal <= 1, "Windkessel: proximal fraction " << proximal);
  std::vector<WindkesselRcr> out;
  for (double a : areas) {
    WindkesselRcr w;
    double R = R_total * A / a;
    w.Rp = proximal * R;
    w.Rd = (1 - proximal) * R;
    w.C = C_total * a / A;
    w.pc = p0;
    out.push_back(w);
  }
  return out;
}

}  // namespace vsph::solver::inflow
