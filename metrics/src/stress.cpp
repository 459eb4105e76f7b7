#include "valvesph/metrics/stress.hpp"

#include <cmath>

namespace vsph::metrics {

double von_mises(const Mat3& sigma) {
  Mat3 s = 0.5 * (sigma + sigma.transpose());
  // sigma_vm = sqrt(3/2 dev(s):dev(s)) (von Mises 1913 distortion-energy criterion).
  Mat3 dev = s - s.trace() / 3.0 * Mat3::Identity();
  return std::sqrt(1.5 * (dev.array() * dev.array()).sum());
}

}  // namespace vsph::metrics
