// valvesph-solve (aortic_fsi) with the particle stage's bileaflet mechanical valve in a closed
// box of water under gravity along the valve axis: the leaflets close on their hinges (mirror
// images of each other) onto the closed stop (impacts with the declared restitution), the
// housing stays fixed, the results carry the step scalar valve_angle_deg and the summary the
// rigid bodies. A leaflet without hinge axis or starting outside its stops is refused with one
// line naming the body and the leaflet, a valve not inside the lumen with one line naming the
// body. About 9 s of CPU on one core.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "particles_stage_dir.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/particle_gen/mechanical_valve.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kDp = 1e-3, kRho0 = 1000;

// Water in a 18 mm box (three wall layers around it) with a 12 mm valve at its centre, axis z,
// leaflets at 50 deg; fluid within dp of a valve particle removed.
vsph::ParticleSet valve_in_box() {
  vsph::pgen::MechanicalValveOptions o;
  o.spacing = kDp;
  o.diameter = 12e-3, o.housing_height = 3e-3, o.housing_thickness = 1.5e-3;
  o.leaflet_thickness = 0.8e-3;
  o.initial_angle = 50 * M_PI / 180;
  vsph::pgen::MechanicalValve mv = vsph::pgen::build_mechanical_valve(o);
  const std::vector<double>& vx = mv.body.at("position").real;
  vsph::ParticleSet set;
  set.attributes["spacing"] = kDp;
  set.attributes["smoothing_length"] = 1.4 * kDp;
  std::vector<double> fl, wl;
  for (int k = -12; k < 12; ++k)
    for (int j = -12; j < 12; ++j)
      for (int i = -12; i < 12; ++i) {
        const double p[3] = {(i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp};
        if (std::max({std::abs(i + 0.5), std::abs(j + 0.5), std::abs(k + 0.5)}) > 9) {
          wl.insert(wl.end(), p, p + 3);
          continue;
        }
        bool clear = true;
        for (size_t q = 0; clear && q < vx.size(); q += 3)
          clear = std::hypot(p[0] - vx[q], p[1] - vx[q + 1], p[2] - vx[q + 2]) >= kDp;
        if (clear) fl.insert(fl.end(), p, p + 3);
      }
  auto& f = set.add_body("fluid", "fluid", fl.size() / 3);
  f.add("position", 3, "m").real = fl;
  f.add("mass", 1, "kg").real.assign(fl.size() / 3, kRho0 * kDp * kDp * kDp);
  auto& w = set.add_body("wall", "boundary", wl.size() / 3);
  w.add("position", 3, "m").real = wl;
  w.add("mass", 1, "kg").real.assign(wl.size() / 3, kRho0 * kDp * kDp * kDp);
  set.bodies.push_back(mv.body);
  return set;
}

fs::path work(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vsph_valve_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}

// Runs valvesph-solve on `set` for `end` (8 ms); returns the exit status, stderr in `err`.
int solve(const fs::path& root, const vsph::ParticleSet& set, std::string& err,
          const std::string& end = "0.008") {
  const fs::path in = vsph::testing::write_particles_stage(root / "particles", set);
  const fs::path c = root / "case.json";
  std::ofstream(c) << R"({"id": "valve", "scenario": "aortic_fsi", "solver": {
    "time": {"duration": )" +
                          end + R"(, "output_interval": 2, "checkpoint_interval": 0.008},
    "fluid": {"density": 1000, "viscosity": 1, "max_speed": 1.0, "gravity": [0, 0, -50],
              "turbulence": "none"},
    "mechanical_valve": {"restitution": 0.2}}})";
  const std::string cmd = std::string(VALVESPH_BIN_DIR) +
                          "/valvesph-solve --threads 1 --log-level error --case " + c.string() +
                          " --in " + in.string() + " --out " + (root / "out").string() + " 2> " +
                          (root / "err.txt").string();
  const int status = std::system(cmd.c_str());
  std::ifstream e(root / "err.txt");
  err.assign(std::istreambuf_iterator<char>(e), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(MechanicalValveStage, LeafletsTurnOnTheirHingesWithinTheStops) {
  const fs::path root = work("run");
  std::string err;
  const vsph::ParticleSet set = valve_in_box();
  ASSERT_EQ(solve(root, set, err), 0) << err;
  vsph::ResultsReader r(root / "out" / "results.h5");
  ASSERT_EQ(r.steps(), 5u);
  const vsph::json first = r.scalars(0), last = r.scalars(r.steps() - 1);
  ASSERT_TRUE(last.contains("valve_angle_deg")) << last.dump();
  ASSERT_EQ(last["valve_angle_deg"].size(), 2u);
  const double a1 = last["valve_angle_deg"][0], a2 = last["valve_angle_deg"][1];
  EXPECT_DOUBLE_EQ(first["valve_angle_deg"][0].get<double>(), 50.0);
  std::printf("valve: leaflet angles after 8 ms %.4f / %.4f deg (from 50)\n", a1, a2);
  // Heavier than the water (2000 kg/m^3) and pulled along -z: both leaflets turn, by the same
  // angle (mirror images; bound 5 % of the turn: round-off of the sums in a different order).
  EXPECT_GT(std::fabs(a1 - 50.0), 0.01);
  EXPECT_NEAR(a1, a2, 0.05 * std::fabs(a1 - 50.0));
  EXPECT_TRUE(a1 >= 30 - 1e-9 && a1 <= 85) << a1;  // deg -> rad -> deg: round-off
  // They reach the closed stop (30 deg) near 6 ms: a plastic-ish impact (restitution 0.2).
  const vsph::json sum = vsph::Manifest::read(root / "out")->summary["rigid_bodies"];
  const vsph::json& l1 = sum["mechanical_valve/leaflet_1"];
  std::printf("valve: leaflet 1 %s\n", l1.dump().c_str());
  ASSERT_GE(l1["impacts"].get<long>(), 1);
  EXPECT_DOUBLE_EQ(l1["angle_range_deg"][0].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(l1["last_rebound_rate_rad_s"].get<double>(),
                   -0.2 * l1["last_impact_rate_rad_s"].get<double>());
  EXPECT_LT(l1["last_impact_rate_rad_s"].get<double>(), 0.0);  // closing onto the stop
  const vsph::json& housing = last["rigid_bodies"]["mechanical_valve/housing"];
  EXPECT_EQ(housing["velocity"], vsph::json::array({0.0, 0.0, 0.0}));
  // The housing's particles (part 0) are where they started, the leaflets' are not.
  const vsph::Body& in = set.body("mechanical_valve");
  std::set<std::array<double, 3>> housing_at;
  size_t housing_n = 0;
  for (size_t i = 0; i < in.count; ++i)
    if (in.at("part").ints[i] == 0) {
      const double* x = in.at("position").real.data() + 3 * i;
      housing_at.insert({x[0], x[1], x[2]}), ++housing_n;
    }
  const std::vector<double> end =
      r.step(r.steps() - 1).body("mechanical_valve").at("position").real;
  size_t unmoved = 0;
  for (size_t q = 0; q < end.size(); q += 3)
    unmoved += housing_at.count({end[q], end[q + 1], end[q + 2]});
  EXPECT_EQ(unmoved, housing_n);
  EXPECT_LT(housing_n, in.count);
  fs::remove_all(root.parent_path());
}

TEST(MechanicalValveStage, MissingHingeAxisOrAStartOutsideTheStopsIsOneLineNamingTheLeaflet) {
  const fs::path root = work("bad");
  vsph::ParticleSet set = valve_in_box();
  vsph::Body* valve = nullptr;
  for (auto& b : set.bodies)
    if (b.name == "mechanical_valve") valve = &b;
  ASSERT_NE(valve, nullptr);
  const vsph::json attributes = valve->attributes;
  std::string err;
  valve->attributes["parts"][1].erase("hinge_axis");
  EXPECT_EQ(solve(root / "axis", set, err), 1);
  EXPECT_NE(err.find("body mechanical_valve, mechanical_valve/leaflet_1: hinge axis missing"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(root / "axis" / "out"));
  valve->attributes = attributes;
  valve->attributes["angle_initial_deg"] = 20.0;
  EXPECT_EQ(solve(root / "stops", set, err), 1);
  EXPECT_NE(
      err.find("mechanical_valve/leaflet_1: starts at 20 deg, outside its stops [30, 85] deg"),
      std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  fs::remove_all(root.parent_path());
}

// The valve moved out of the box: wholly (no fluid near any of its particles), or 6 mm across
// the wall (the box wall given its normals and layers, as the particle stage writes them):
// one line naming the body and what is wrong, no output.
TEST(MechanicalValveStage, AValveOutsideTheLumenIsOneLineNamingTheBody) {
  const fs::path root = work("outside");
  vsph::ParticleSet set = valve_in_box();
  vsph::Body& valve = set.bodies.back();
  ASSERT_EQ(valve.name, "mechanical_valve");
  const std::vector<double> at = valve.at("position").real;
  const vsph::json attributes = valve.attributes;
  auto shift = [&](double dx) {
    valve.at("position").real = at;
    for (size_t q = 0; q < at.size(); q += 3) valve.at("position").real[q] += dx;
    valve.attributes = attributes;
    for (auto& part : valve.attributes["parts"])
      for (const char* k : {"hinge_point", "centre_of_mass"})
        if (part.contains(k)) part[k][0] = part[k][0].get<double>() + dx;
  };
  std::string err;
  shift(40 * kDp);
  EXPECT_EQ(solve(root / "away", set, err), 1);
  EXPECT_NE(err.find("body mechanical_valve (rigid_body): no fluid particle within the kernel "
                     "support of any of its"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("the valve does not sit inside the lumen"), std::string::npos) << err;
  std::printf("valve away from the lumen: %s", err.c_str());
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(root / "away" / "out"));
  // Wall normals out of the box along its nearest face, layer k at (9.5 + k) dp from the centre.
  vsph::Body& wall = set.bodies[1];
  ASSERT_EQ(wall.name, "wall");
  auto& n = wall.add("normal", 3, "1").real;
  auto& layer = wall.add("layer", 1, "1", true).ints;
  const std::vector<double>& wx = wall.at("position").real;
  for (size_t i = 0; i < wall.count; ++i) {
    int a = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(wx[3 * i + k]) > std::abs(wx[3 * i + a])) a = k;
    n[3 * i + a] = wx[3 * i + a] > 0 ? 1.0 : -1.0;
    layer[i] = static_cast<int>(std::lround(std::abs(wx[3 * i + a]) / kDp - 9.5));
  }
  shift(6 * kDp);
  EXPECT_EQ(solve(root / "across", set, err), 1);
  EXPECT_NE(err.find("body mechanical_valve (rigid_body): "), std::string::npos) << err;
  EXPECT_NE(err.find("particles lie past the lumen surface (up to"), std::string::npos) << err;
  std::printf("valve across the wall: %s", err.c_str());
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(root / "across" / "out"));
  // In place, with the same wall normals, the valve is inside: the check passes and it runs.
  shift(0);
  EXPECT_EQ(solve(root / "inside", set, err, "0.0005"), 0) << err;
  fs::remove_all(root.parent_path());
}
