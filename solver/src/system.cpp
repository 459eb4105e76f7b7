#include "valvesph/solver/system.hpp"

#include "valvesph/core/check.hpp"

namespace vsph::solver {

void System::configure(const Domain& d, double h, int dim) {
  domain = d;
  kernel = WendlandC2(h, dim);
  grid = CellGrid(d, kernel.support());
}

Model& System::add(std::unique_ptr<Model> m) {
  models.push_back(std::move(m));
  return *models.back();
}

BodyDynamics& System::body_dynamics(int b) {
  VSPH_CHECK(b >= 0 && b < static_cast<int>(store.bodies().size()), "no body " << b);
  if (dynamics.size() < store.bodies().size()) dynamics.resize(store.bodies().size());
  return dynamics[static_cast<size_t>(b)];
}

size_t System::create_particles(int b, size_t count) {
  size_t first = store.append(b, count);
  int32_t* id = store.ints("id");
  for (size_t i = first; i < first + count; ++i) id[i] = next_id++;
  return first;
}

}  // namespace vsph::solver
