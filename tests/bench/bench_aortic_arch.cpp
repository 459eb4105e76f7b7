// The patient aortic arch's step (examples/aortic_arch/case.json: 2 mm, ~17 k particles, inlet
// and outlet buffers, RCR Windkessels, mDBC walls, shifting, wall collision, leak check,
// symplectic), for speed. The particles come from the case's own particles stage (run here
// with `valvesph run ... --to particles` on ../shared's STL), or from VALVESPH_BENCH_ARCH_
// PARTICLES=<folder holding particles.h5>; the System is valvesph-solve's (setup_fluid). Every
// model is wrapped in a timer, so each one's begin_step / compute / end_step is timed from here;
// the fluid model's mDBC fits and SPS velocity gradient are timed again on their own on the
// final state, and an output (WSS, snapshot written to results.h5) is timed on its own.
// Prints particle-steps/s and particle-evaluations/s overall, the share of each stage, and
// the CPU hours one case run (solver.time.duration) would take at this dt and CPU per step. Env:
// VALVESPH_BENCH_STEPS (default 20, after 3 warm-up steps), VALVESPH_BENCH_THREADS (default 1 and
// 2). Starts from rest at t = 0 (inflow still ramping): the neighbour work per evaluation is that
// of the cycle, the buffer transfers less.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../shared_data.hpp"
#include "valvesph/core/case.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/solver/fluid/wall_mdbc.hpp"
#include "valvesph/solver/fluid/wall_shear_stress.hpp"
#include "valvesph/solver/parallel.hpp"
#include "valvesph/solver/run/fluid_run.hpp"
#include "valvesph/solver/run/scenario.hpp"

using namespace vsph;
using namespace vsph::solver;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of this process, all threads (the scheduler's count, not the tick's).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Wall and CPU (all threads) seconds: on a machine shared with other jobs the CPU time per
// stage is the steadier figure.
struct Tally {
  double wall = 0, cpu = 0;
  void reset() { wall = cpu = 0; }
};
template <class F>
void timed(Tally& t, F&& f) {
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  f();
  t.wall += since(t0);
  t.cpu += cpu_seconds() - c0;
}

// A model with a stopwatch on each call the integrator makes.
class Timed : public Model {
 public:
  explicit Timed(std::unique_ptr<Model> m) : m_(std::move(m)) {}
  std::string name() const override { return m_->name(); }
  void begin_step(System& s) override {
    timed(begin, [&] { m_->begin_step(s); });
  }
  void compute(System& s) override {
    timed(comp, [&] { m_->compute(s); });
  }
  void integrate(System& s, Update u, double dt) override {
    timed(begin, [&] { m_->integrate(s, u, dt); });
  }
  double max_dt(const System& s) const override { return m_->max_dt(s); }
  void end_step(System& s) override {
    timed(end, [&] { m_->end_step(s); });
  }
  void before_write(System& s) override { m_->before_write(s); }
  void reset() { begin.reset(), comp.reset(), end.reset(); }
  Tally begin, comp, end;  // begin_step and integrate; compute; end_step

 private:
  std::unique_ptr<Model> m_;
};

// The arch's particles stage folder: the given one, or one made here from the case.
fs::path particles_dir(const fs::path& work) {
  if (const char* d = std::getenv("VALVESPH_BENCH_ARCH_PARTICLES")) return d;
  const std::string cmd = std::string(VALVESPH_BIN_DIR) + "/valvesph run " + VALVESPH_SOURCE_DIR +
                          "/examples/aortic_arch/case.json --out " + work.string() +
                          " --to particles --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return work / "aortic_arch" / "particles";
}

}  // namespace

TEST(Bench, AorticArchStep) {
  VALVESPH_NEED_SHARED(VALVESPH_SHARED_DIR "/data/aorta/aortic_arch_5outlets_cm.stl");
  const fs::path work = fs::temp_directory_path() / ("vsph_bench_arch_" + std::to_string(getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path pdir = particles_dir(work);
  ASSERT_TRUE(fs::is_regular_file(pdir / "particles.h5")) << pdir;
  const Case kase = load_case(fs::path(VALVESPH_SOURCE_DIR) / "examples/aortic_arch/case.json");
  const std::vector<Scenario> table{{"aortic_fsi", declare_fluid, run_fluid}};
  const Config solver = kase.config("solver", *solver_schema(table));
  const double output_interval = solver.section("time").si("output_interval");
  const double end_time = solver::read_time_section(solver.section("time")).end;  // the case's run
  const int steps =
      std::getenv("VALVESPH_BENCH_STEPS") ? std::atoi(std::getenv("VALVESPH_BENCH_STEPS")) : 20;
  std::vector<int> thread_counts{1, 2};
  if (std::getenv("VALVESPH_BENCH_THREADS"))
    thread_counts = {std::atoi(std::getenv("VALVESPH_BENCH_THREADS"))};
  for (int threads : thread_counts) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    StageContext ctx{kase, {{"solver", solver}}, {pdir}, work / "out", work / "out", work / "scr"};
    std::unique_ptr<FluidSetup> f = setup_fluid(ctx);
    System& s = f->s;
    std::vector<Timed*> wrapped;
    for (auto& m : s.models) {
      auto t = std::make_unique<Timed>(std::move(m));
      wrapped.push_back(t.get());
      m = std::move(t);
    }
    for (int k = 0; k < 3; ++k) f->integ->step(s);  // warm-up
    for (Timed* t : wrapped) t->reset();
    const double t_start = s.time;
    Tally run;
    timed(run, [&] {
      for (int k = 0; k < steps; ++k) f->integ->step(s);
    });
    const size_t n = s.store.size();
    const double evals = 2.0 * steps;  // symplectic (the case's scheme): two per step
    Tally models;
    for (Timed* t : wrapped)
      for (const Tally* x : {&t->begin, &t->comp, &t->end})
        models.wall += x->wall, models.cpu += x->cpu;
    // The fluid model's parts that the bench can call on their own (same state, same work).
    const fluid::FluidModel& fm = *f->fluid;
    const int reps = 5;
    Tally mdbc, sps;
    for (int k = 0; k < reps; ++k)
      timed(mdbc, [&] {
        fluid::mdbc_wall_density(s, fm.fluid_mask(), fm.mdbc_mask(), fm.params().eos.rho0);
      });
    std::vector<double> G(9 * n);
    SoaPositions xs;
    xs.assign(s.store.real("position"), n);
    for (int k = 0; k < reps; ++k)
      for (const BodyRange& br : s.store.bodies())
        if (fm.fluid_mask() & body_bit(s.store.body_index(br.name)))
          timed(sps, [&] {
            fluid::velocity_gradient(s.grid, s.kernel, xs, s.store.real("viscous_velocity"),
                                     s.store.real("mass"), s.store.real("density"), br.begin,
                                     br.end, fm.fluid_mask() | fm.boundary_mask(), G.data());
          });
    // One output: the models' pre-write checks, WSS of every wall, the snapshot appended.
    BodyMask walls = 0;
    for (const BodyRange& b : s.store.bodies())
      if (b.kind == "boundary") walls |= body_bit(s.store.body_index(b.name));
    fluid::WallShearParams wp;
    wp.viscosity = fm.params().viscosity;
    wp.density = fm.params().eos.rho0;
    Tally check, wss, write;
    timed(check, [&] {
      for (auto& m : s.models) m->before_write(s);
    });
    timed(wss,
          [&] { fluid::wall_shear_stress(s, walls, fm.fluid_mask(), wp, s.store.real("wss")); });
    timed(write, [&] {
      ResultsWriter w = ResultsWriter::create(work / "results.h5");
      w.append(s.time, s.store.to_set({"position", "velocity", "density", "pressure", "wss"}));
      w.flush();
    });
    const double dt_mean = (s.time - t_start) / steps;
    const double steps_per_output = output_interval / dt_mean;
    const BodyRange& fr = s.store.body("fluid");
    std::printf(
        "aortic arch, %d thread(s): %zu particles (%zu fluid), %d symplectic steps in %.2f s: "
        "%.2f steps/s, %.3g particle-steps/s, %.3g particle-evaluations/s; CPU %.2f s (%.3g "
        "particle-steps per CPU-s); mean dt %.3g s\n",
        threads, n, fr.size(), steps, run.wall, steps / run.wall, steps * double(n) / run.wall,
        evals * double(n) / run.wall, run.cpu, steps * double(n) / run.cpu, dt_mean);
    std::printf("  %-42s %9s %9s %7s\n", "stage", "wall ms", "CPU ms", "CPU %");
    auto line = [&](const std::string& what, const Tally& t, double per) {
      if (t.wall * per < 1e-5) return;  // below 0.01 ms a step
      std::printf("  %-42s %9.2f %9.2f %6.1f %%\n", what.c_str(), 1e3 * t.wall * per,
                  1e3 * t.cpu * per, 100.0 * t.cpu * per * steps / run.cpu);
    };
    const double per_step = 1.0 / steps;
    for (Timed* t : wrapped) {
      line(t->name() + ": compute", t->comp, per_step);
      line(t->name() + ": begin_step + integrate", t->begin, per_step);
      line(t->name() + ": end_step", t->end, per_step);
    }
    line("integrator (sorts, updates, checks)", {run.wall - models.wall, run.cpu - models.cpu},
         per_step);
    std::printf("  of the fluid compute, timed alone on the final state (x2 evaluations):\n");
    line("  mDBC wall density", mdbc, 2.0 / reps);
    line("  SPS velocity gradient", sps, 2.0 / reps);
    std::printf(
        "  one output every %.0f steps at this dt (CPU ms): checks %.1f, WSS %.1f, snapshot "
        "%.1f; %.2f ms a step\n",
        steps_per_output, 1e3 * check.cpu, 1e3 * wss.cpu, 1e3 * write.cpu,
        1e3 * (check.cpu + wss.cpu + write.cpu) / steps_per_output);
    // At this dt and CPU time per step (the start's; the cycle's speeds shorten dt a little).
    const double cycle_steps = end_time / dt_mean, cpu_h = cycle_steps * run.cpu / steps / 3600;
    std::printf(
        "  %.2f s simulated = %.0f steps at this dt: %.2f CPU-h (%.2f h on 2 cores if the step "
        "scaled perfectly)\n",
        end_time, cycle_steps, cpu_h, cpu_h / 2);
    EXPECT_GT(fm.stats().pairs, 0);
    EXPECT_GT(fm.mdbc_stats().linear, 0u);
  }
  fs::remove_all(work);
}
