// A simulation: the particle store, the box and neighbour grid, the kernel, the clock, and the
// models (fluid, elastic solid, rigid body, ...) that add their rates each evaluation.
#pragma once
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/solver/cell_grid.hpp"
#include "valvesph/solver/kernel.hpp"
#include "valvesph/solver/particle_store.hpp"

namespace vsph::solver {

/// How the integrator moves a body: Free integrates position and velocity from "acceleration";
/// Fixed leaves both to the models (walls, prescribed motion); Driven leaves both to its
/// model's integrate() (rigid bodies), while the other models add to its "acceleration" as for
/// a Free body (the fluid's reaction). Density is integrated from "density_rate" for every body
/// whose `integrate_density` is set.
enum class Motion { Free, Fixed, Driven };

/// The scheme's updates of the state, after each of which Model::integrate is called: the
/// symplectic half step (rates at t^n) and full step (rates at t^{n+1/2}), or a Verlet step.
enum class Update { HalfStep, FullStep, VerletStep };

struct BodyDynamics {
  Motion motion = Motion::Fixed;
  bool integrate_density = false;
};

struct System;

/// One physics model acting on some bodies. Models are called in the order they were added.
class Model {
 public:
  virtual ~Model() = default;
  virtual std::string name() const = 0;
  /// Once, after the store is filled: register fields, set the dynamics of its bodies.
  virtual void setup(System&) {}
  /// At the start of each step, before sorting: create or delete particles (buffers), set
  /// prescribed positions and velocities.
  virtual void begin_step(System&) {}
  /// Each evaluation (twice per symplectic step): add to "acceleration" and "density_rate".
  virtual void compute(System&) = 0;
  /// After the integrator's update `u` of the particles with step dt: moves the Driven bodies
  /// this model owns (from its own state and the rates of the last evaluation).
  virtual void integrate(System&, Update /*u*/, double /*dt*/) {}
  /// The largest step this model allows at the current state (after compute()), safety
  /// factors (CFL number) included.
  virtual double max_dt(const System&) const { return std::numeric_limits<double>::infinity(); }
  /// After each full step (clamps, diagnostics, boundary ODEs).
  virtual void end_step(System&) {}
  /// Before each results snapshot and checkpoint is written (a check of the state).
  virtual void before_write(System&) {}
  /// Adds this model's figures to a results snapshot's step scalars.
  virtual void step_scalars(const System&, json&) const {}
  /// At the end of the run: adds its figures (and warnings) to the stage summary; `wall_s`
  /// is the run's wall time.
  virtual void summarize(const System&, json&, double /*wall_s*/) const {}
  /// State outside the particle store (ODEs, counters) for checkpoints.
  virtual json state() const { return json::object(); }
  virtual void restore(const json&) {}
  /// Restores after the checkpoint's store is in place (a model whose state lives in store
  /// fields reads it here); by default restore(json).
  virtual void restore(System&, const json& j) { restore(j); }
  /// Whether compute() visits neighbours: the integrator sorts the store by cell each
  /// evaluation only if some model does (a model of its own neighbourhoods, as the
  /// total-Lagrangian leaflets, keeps its bodies in their order).
  virtual bool needs_neighbours() const { return true; }
};

struct System {
  ParticleStore store;
  Domain domain;
  CellGrid grid;
  WendlandC2 kernel;
  double spacing = 0.0;  // initial particle spacing dp
  std::array<double, 3> gravity{0, 0, 0};
  std::vector<BodyDynamics> dynamics;  // per body
  std::vector<std::unique_ptr<Model>> models;
  double time = 0.0;
  long step = 0;
  double dt = 0.0;  // step used by the last step
  double eval_time = 0.0;  // time of the state being evaluated (t^n, then t^n + dt/2)
  int32_t next_id = 0;  // the "id" field of the next particle a model creates

  /// Appends `count` particles to body b with fresh ids; returns the first index.
  size_t create_particles(int b, size_t count);

  /// The box, kernel (h) and grid; the grid's cells are the kernel support wide.
  void configure(const Domain& d, double h, int dim = 3);
  Model& add(std::unique_ptr<Model> m);
  BodyDynamics& body_dynamics(int b);
  /// Index of body `name`, or -1.
  int body(const std::string& name) const { return store.body_index(name); }
};

}  // namespace vsph::solver
