#include "valvesph/solver/run/run_loop.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "valvesph/core/check.hpp"
#include "valvesph/core/interrupt.hpp"
#include "valvesph/core/log.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/solver/run/checkpoint.hpp"

namespace vsph::solver {

namespace {

constexpr double kEps = 1e-12;  // s: times this close count as reached

// A finished run continued to a later end time: its final checkpoint and results start the
// scratch folder, if that run was made with the same configuration (but its end) and inputs.
void continue_finished_run(const StageContext& ctx, const fs::path& ckpt, const fs::path& results) {
  if (!ctx.resume || fs::exists(ckpt) || !fs::exists(ctx.final_out / "checkpoint.h5") ||
      !fs::exists(ctx.final_out / "results.h5"))
    return;
  const std::string why = ctx.resume_mismatch(ctx.final_out / "manifest.json");
  if (!why.empty()) {
    log::info() << "--resume: the finished run in " << ctx.final_out.string()
                << " is not continued (" << why << ")";
    return;
  }
  fs::create_directories(ctx.scratch);
  ctx.mark_checkpoint_dir(ctx.scratch);
  fs::copy_file(ctx.final_out / "checkpoint.h5", ckpt, fs::copy_options::overwrite_existing);
  fs::copy_file(ctx.final_out / "results.h5", results, fs::copy_options::overwrite_existing);
}

// Bodies, counts and field shapes of each results step for results.xdmf.
void write_results_xdmf(const fs::path& dir, Simulation& sim) {
  ResultsReader r(dir / "results.h5");
  const ParticleSet shape = sim.layout();
  std::vector<ParticleSet> sets;
  for (size_t k = 0; k < r.steps(); ++k) {
    const ParticleSet p = r.step(k, {"position"});
    ParticleSet s = shape;
    for (Body& b : s.bodies) {
      b.count = p.body(b.name).count;
      for (Field& f : b.fields) f.real.clear(), f.ints.clear();
    }
    sets.push_back(std::move(s));
  }
  std::vector<XdmfFrame> frames;
  for (size_t k = 0; k < sets.size(); ++k)
    frames.push_back({r.times()[k], step_group(k), &sets[k]});
  write_xdmf(dir / "results.xdmf", "results.h5", frames, true);
}

}  // namespace

void run_simulation(StageContext& ctx, Simulation& sim, const RunSchedule& when) {
  VSPH_CHECK(when.output_interval > 0.0,
             "output interval " << when.output_interval << " s must be > 0");
  VSPH_CHECK(when.checkpoint_interval > 0.0,
             "solver.time.checkpoint_interval " << when.checkpoint_interval << " s must be > 0");
  const fs::path ckpt = ctx.scratch / "checkpoint.h5", results = ctx.scratch / "results.h5";
  const double t_first = sim.time();
  RunFigures fig;
  auto run_state = [&] {
    return json{{"steps", fig.steps}, {"dt_min", fig.dt_min}, {"dt_max", fig.dt_max}};
  };
  auto output = [&](const fs::path& file) {
    ResultsWriter w = ResultsWriter::open(file);
    const ParticleSet set = sim.snapshot();
    w.set_scalars(w.append(sim.time(), set), sim.scalars());
    w.flush();
    ++fig.outputs;
  };
  continue_finished_run(ctx, ckpt, results);
  if (ctx.resume && fs::is_regular_file(ckpt)) {
    load_checkpoint_or_discard(ckpt, [&] {
      const json run = sim.load(ckpt);
      VSPH_CHECK(run.contains("steps"), "checkpoint lacks its run state");
      fig.steps = run.at("steps");
      fig.dt_min = run.at("dt_min");
      fig.dt_max = run.at("dt_max");
      VSPH_CHECK(fs::is_regular_file(results), results.string() << ": no results to resume");
      ResultsWriter w = ResultsWriter::open(results);
      w.truncate_after(sim.time() + kEps);
      w.flush();
      fig.outputs = w.times().size();
    });
    log::info() << "resuming from the checkpoint at t = " << sim.time() << " s (step " << fig.steps
                << ")";
  } else {
    if (ctx.resume)
      log::info() << "--resume: no checkpoint in " << ctx.scratch.string() << ", starting anew";
    // Built beside the scratch folder and renamed into place: a scratch folder that exists
    // always holds a checkpoint and its results.
    fs::path fresh = ctx.scratch;
    fresh += ".new";
    fs::remove_all(fresh);
    fs::create_directories(fresh);
    ctx.mark_checkpoint_dir(fresh);
    ResultsWriter::create(fresh / "results.h5");
    sim.before_write(true);
    if (sim.time() >= when.start - kEps) output(fresh / "results.h5");
    sim.save(fresh / "checkpoint.h5", run_state());
    fs::remove_all(ctx.scratch);
    fs::rename(fresh, ctx.scratch);
  }

  auto next_output = [&] { return when.start + double(fig.outputs) * when.output_interval; };
  auto next_checkpoint = [&] {
    const double k = std::floor((sim.time() - when.start) / when.checkpoint_interval + 1e-9);
    return when.start + (std::max(k, -1.0) + 1.0) * when.checkpoint_interval;
  };
  double next_out = next_output(), next_ck = next_checkpoint();
  Progress progress(when.label, when.end - t_first, "s");
  progress.resume_at(sim.time() - t_first);
  const auto wall0 = std::chrono::steady_clock::now();
  const StopRequest stop;
  while (sim.time() < when.end - kEps) {
    const double t_stop = sim.time() < when.start - kEps ? when.start : INFINITY;
    double dt = 0.0;
    bool out_due = false, ck_due = false;
    try {
      dt = sim.advance(t_stop);
      fig.dt_min = fig.steps == 0 ? dt : std::min(fig.dt_min, dt);
      fig.dt_max = std::max(fig.dt_max, dt);
      ++fig.steps;
      ++fig.steps_this_run;
      out_due = sim.time() >= next_out - kEps;
      ck_due = sim.time() >= next_ck - kEps || sim.time() >= when.end - kEps;
      if (out_due || ck_due || stop.signal()) sim.before_write(false);
    } catch (const BlowUp& e) {
      VSPH_FAIL("blow-up: " << e.what() << " (the last checkpoint is kept in " << ckpt.string()
                            << "; a run with a changed case starts from the beginning)");
    }
    if (out_due) {
      output(results);
      next_out = next_output();
    }
    if (ck_due || stop.signal()) {
      sim.save(ckpt, run_state());
      next_ck = next_checkpoint();
    }
    if (stop.signal()) throw_interrupted(stop.signal(), sim.time(), fig.steps, ckpt);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    char extra[128];
    std::snprintf(extra, sizeof extra, "step %ld, dt %.3g s, %.1f steps/s", fig.steps, dt,
                  double(fig.steps_this_run) / std::max(wall, 1e-9));
    progress.update(sim.time() - t_first, extra);
  }
  progress.finish();

  compact_results(results);
  fs::rename(results, ctx.out / "results.h5");
  fs::copy_file(ckpt, ctx.out / "checkpoint.h5", fs::copy_options::overwrite_existing);
  write_results_xdmf(ctx.out, sim);
  fig.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  sim.summarize(ctx.summary, fig);
}

double SystemSimulation::advance(double t_stop) {
  integ_.step(s_, t_stop - s_.time);
  return s_.dt;
}

void SystemSimulation::before_write(bool /*initial*/) {
  for (auto& m : s_.models) m->before_write(s_);
}

json SystemSimulation::scalars() {
  json j{{"step", s_.step}, {"dt", s_.dt}};
  for (const auto& m : s_.models) m->step_scalars(s_, j);
  return j;
}

void SystemSimulation::save(const fs::path& file, const json& run) const {
  write_checkpoint(file, s_, run);
}

json SystemSimulation::load(const fs::path& file) { return read_checkpoint(file, s_); }

void SystemSimulation::summarize(json& summary, const RunFigures& run) {
  summary["steps"] = s_.step;
  summary["simulated_time_s"] = s_.time;
  summary["outputs"] = run.outputs;
  summary["particles"] = s_.store.size();
  summary["dt_min_s"] = run.dt_min;
  summary["dt_max_s"] = run.dt_max;
  summary["steps_per_s"] = double(run.steps_this_run) / std::max(run.wall_s, 1e-9);
  for (const auto& m : s_.models) m->summarize(s_, summary, run.wall_s);
}

}  // namespace vsph::solver
