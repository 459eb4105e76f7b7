// One run loop for every scenario: steps a Simulation to the end time, writes results.h5
// snapshots on a fixed interval from the start of the results, checkpoints (and --resume,
// continuing a finished run to a later end time), stops on SIGTERM/SIGINT with a checkpoint,
// shows progress, names a blow-up, and at the end moves results.h5 and checkpoint.h5 into the
// stage's folder beside results.xdmf. A scenario gives a Simulation and its schedule.
#pragma once
#include <string>

#include "valvesph/core/particles.hpp"
#include "valvesph/core/stage.hpp"
#include "valvesph/solver/integrator.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver {

/// What the loop measured, for the scenario's summary.
struct RunFigures {
  long steps = 0;                     // steps since t = 0, resumed runs included
  long steps_this_run = 0;            // steps this process took
  double dt_min = 0.0, dt_max = 0.0;  // over all steps (0 before the first)
  size_t outputs = 0;                 // results.h5 snapshots
  double wall_s = 0.0;  // this process's wall time from the loop's start to its outputs
};

/// A scenario's state as the run loop drives it.
class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual double time() const = 0;
  /// One step that ends no later than t_stop (a preload's end, where the results begin);
  /// returns its size. Throws BlowUp when the state is not physical any more.
  virtual double advance(double t_stop) = 0;
  /// Before each output and checkpoint (a check that throws BlowUp on a bad state); `initial`:
  /// the state the run starts from.
  virtual void before_write(bool /*initial*/) {}
  /// The results.h5 snapshot of the current state and its step scalars.
  virtual ParticleSet snapshot() = 0;
  virtual json scalars() = 0;
  /// Bodies, counts and field shapes of the snapshots (data not needed): results.xdmf.
  virtual ParticleSet layout() { return snapshot(); }
  /// Writes a checkpoint of the current state carrying `run` (the loop's state), atomically.
  virtual void save(const fs::path& file, const json& run) const = 0;
  /// Restores a checkpoint written by save() with the same case; returns its `run`.
  virtual json load(const fs::path& file) = 0;
  /// The scenario's figures for the stage summary.
  virtual void summarize(json& summary, const RunFigures& run) = 0;
};

struct RunSchedule {
  double start = 0.0;  // results begin here (the state may start earlier: a preload)
  double end = 0.0;
  double output_interval = 0.0;      // results.h5 snapshots at start + k x this
  double checkpoint_interval = 0.0;  // checkpoints at start + k x this, and at the end
  std::string label = "solver";      // the progress line's
};

/// Runs `sim` to `when.end` in ctx.scratch and writes the stage's outputs into ctx.out; fills
/// the summary through sim.summarize. Throws naming the blow-up, or Interrupted after saving a
/// checkpoint on SIGTERM/SIGINT.
void run_simulation(StageContext& ctx, Simulation& sim, const RunSchedule& when);

/// A Simulation over a System stepped by a TimeIntegrator: snapshots of the output fields,
/// scalars and summaries from the models, checkpoints of the store and the models' states.
class SystemSimulation : public Simulation {
 public:
  SystemSimulation(System& s, TimeIntegrator& integ, std::vector<std::string> output_fields)
      : s_(s), integ_(integ), fields_(std::move(output_fields)) {}
  double time() const override { return s_.time; }
  double advance(double t_stop) override;
  void before_write(bool initial) override;
  ParticleSet snapshot() override { return s_.store.to_set(fields_); }
  json scalars() override;
  ParticleSet layout() override { return s_.store.to_set(fields_); }
  void save(const fs::path& file, const json& run) const override;
  json load(const fs::path& file) override;
  void summarize(json& summary, const RunFigures& run) override;

 protected:
  System& s_;
  TimeIntegrator& integ_;
  std::vector<std::string> fields_;
};

}  // namespace vsph::solver
