#include "valvesph/solver/run/checkpoint.hpp"

#include <sstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"

namespace vsph::solver {

void throw_interrupted(int sig, double t, long step, const std::filesystem::path& checkpoint) {
  std::ostringstream os;
  os << "interrupted by " << signal_name(sig) << " at t = " << t << " s (step " << step
     << "): the checkpoint is kept in " << checkpoint.string()
     << "; run the stage again with --resume (the driver does) to continue";
  throw Interrupted(sig, os.str());
}

void write_checkpoint(const std::filesystem::path& path, const System& s, const json& run) {
  ParticleSet set = s.store.to_set({}, true);
  json reg = json::array();
  for (const FieldInfo& f : s.store.fields())
    reg.push_back({{"name", f.name}, {"bodies", f.bodies}, {"output", f.output}});
  json models = json::object();
  for (const auto& m : s.models) models[m->name()] = m->state();
  set.attributes["checkpoint"] = {{"time", s.time},       {"step", s.step}, {"dt", s.dt},
                                  {"next_id", s.next_id}, {"fields", reg},  {"models", models},
                                  {"run", run}};
  AtomicPath out(path);
  write_particles_file(out.tmp(), set);
  out.commit();
}

json read_checkpoint(const std::filesystem::path& path, System& s) {
  VSPH_CHECK(std::filesystem::is_regular_file(path), path.string() << ": no checkpoint to resume");
  ParticleSet set = read_particles_file(path);
  VSPH_CHECK(set.attributes.contains("checkpoint"), path.string() << ": not a solver checkpoint");
  json cp = set.attributes["checkpoint"];
  set.attributes.erase("checkpoint");
  ParticleStore st = ParticleStore::from_set(set);
  // Same bodies in the same order, and every field the run registered.
  VSPH_CHECK(st.bodies().size() == s.store.bodies().size(),
             path.string() << ": checkpoint bodies do not match the particle input");
  for (const FieldInfo& f : s.store.fields())
    VSPH_CHECK(f.name == ParticleStore::kBodyField || st.has(f.name),
               path.string() << ": checkpoint lacks field " << f.name);
  for (const json& r : cp["fields"]) {
    std::string name = r["name"];
    if (!st.has(name)) continue;
    FieldInfo& fi = st.info(name);
    fi.bodies = r["bodies"].get<std::vector<std::string>>();
    fi.output = r["output"];
  }
  s.store = std::move(st);
  s.time = cp["time"];
  s.step = cp["step"];
  s.dt = cp["dt"];
  s.next_id = cp["next_id"];
  for (auto& m : s.models)
    if (cp["models"].contains(m->name())) m->restore(s, cp["models"][m->name()]);
  return cp.value("run", json::object());
}

}  // namespace vsph::solver
