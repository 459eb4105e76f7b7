#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"

using namespace vsph;

namespace {

ParticleSet sample() {
  ParticleSet s;
  s.attributes = {{"spacing", 5e-4}, {"smoothing_length", 7e-4}};
  Body& f = s.add_body("fluid", "fluid", 3);
  f.attributes = {{"density", 1060.0}};
  f.add("position", 3, "m").real = {0, 0, 0, 1e-3, 0, 0, 0, 2e-3, 0};
  f.add("volume", 1, "m^3").real = {1e-10, 1e-10, 1e-10};
  Body& l = s.add_body("leaflets", "elastic_solid", 2);
  l.add("position", 3, "m").real = {1, 2, 3, 4, 5, 6};
  l.add("region", 1, "1", true).ints = {kRegionA2, kRegionP3};
  return s;
}

}  // namespace

TEST(Particles, H5RoundTrip) {
  fs::path p = fs::temp_directory_path() / ("vsph_particles_" + std::to_string(::getpid()) + ".h5");
  write_particles_file(p, sample());
  ParticleSet r = read_particles_file(p);
  ASSERT_EQ(r.bodies.size(), 2u);
  EXPECT_EQ(r.attributes["spacing"], 5e-4);
  const Body& f = r.body("fluid");
  EXPECT_EQ(f.kind, "fluid");
  EXPECT_EQ(f.count, 3u);
  EXPECT_EQ(f.attributes["density"], 1060.0);
  EXPECT_EQ(f.at("position").components, 3);
  EXPECT_EQ(f.at("position").unit, "m");
  EXPECT_DOUBLE_EQ(f.at("position").real[7], 2e-3);
  const Body& l = r.body("leaflets");
  EXPECT_TRUE(l.at("region").integer);
  EXPECT_EQ(l.at("region").ints[1], kRegionP3);
  EXPECT_EQ(region_name(kRegionP3), "P3");
  fs::remove(p);
}

TEST(Particles, SetAttributesAreReadAloneAndChecked) {
  fs::path p = fs::temp_directory_path() / ("vsph_attrs_" + std::to_string(::getpid()) + ".h5");
  write_particles_file(p, sample());
  {
    h5::Handle f = h5::open_file(p);
    EXPECT_EQ(read_set_attributes(f.id(), "x")["spacing"], 5e-4);
  }
  h5::Handle f = h5::create_file(p);
  EXPECT_EQ(read_set_attributes(f.id(), "x"), json::object());  // none: empty
  h5::set_attr(f.id(), "attributes", std::string("{bad"));
  try {
    read_set_attributes(f.id(), "the.h5");
    ADD_FAILURE() << "bad attributes accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "the.h5: attributes are not valid JSON");
  }
  f = h5::Handle();
  fs::remove(p);
}

TEST(Particles, FieldSizesAreChecked) {
  ParticleSet s;
  Body& b = s.add_body("wall", "boundary", 4);
  b.add("position", 3, "m").real.resize(5);
  EXPECT_THROW(b.validate(), Error);
  EXPECT_THROW(b.add("position", 3, "m"), Error);
  EXPECT_THROW(s.body("fluid"), Error);
}

TEST(Results, TimeSeriesAndXdmf) {
  fs::path dir = fs::temp_directory_path() / ("vsph_results_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ParticleSet s = sample();
  {
    ResultsWriter w = ResultsWriter::create(dir / "results.h5");
    w.append(0.0, s);
    s.body("fluid").at("position").real[0] = 0.5;
    w.append(0.01, s);
    w.append(0.02, s);
    EXPECT_THROW(w.append(0.01, s), Error);
    w.truncate_after(0.015);  // as a resume from a checkpoint at 0.015 s would
  }
  ResultsReader r(dir / "results.h5");
  ASSERT_EQ(r.steps(), 2u);
  EXPECT_DOUBLE_EQ(r.times()[1], 0.01);
  EXPECT_DOUBLE_EQ(r.step(1, {"position"}).body("fluid").at("position").real[0], 0.5);
  EXPECT_FALSE(r.step(1, {"position"}).body("fluid").has("volume"));
  EXPECT_THROW(r.step(5), Error);

  std::vector<XdmfFrame> frames{{0.0, step_group(0), &s}, {0.01, step_group(1), &s}};
  write_xdmf(dir / "results.xdmf", "results.h5", frames, true);
  std::ifstream in(dir / "results.xdmf");
  std::string x((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.01\"/>"), std::string::npos);
  EXPECT_NE(x.find("results.h5:/steps/000001/leaflets/region"), std::string::npos);
  EXPECT_NE(x.find("NumberOfElements=\"3\""), std::string::npos);
  fs::remove_all(dir);
}

// A resumed run drops the steps after its checkpoint; compacting the finished file keeps every
// step and its scalars, and leaves it the size of an uninterrupted run's. (Within one process
// HDF5 reuses the freed space; the growth the compaction removes comes from runs killed with
// the file open, measured in the solver's kill/resume runs.)
TEST(Results, CompactionReclaimsDroppedSteps) {
  fs::path dir = fs::temp_directory_path() / ("vsph_compact_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ParticleSet big = sample();
  Body& f = big.body("fluid");
  f.count = 20000;
  f.at("position").real.resize(3 * f.count);
  f.at("volume").real.assign(f.count, 1e-10);
  unsigned lcg = 1;  // data that does not compress away
  for (double& x : f.at("position").real) x = (lcg = lcg * 1664525u + 1013904223u) * 1e-12;
  auto write = [&](const fs::path& p, bool with_resumes) {
    ResultsWriter::create(p);
    for (int k = 0; k < 4; ++k) {
      if (with_resumes && k == 3) {
        for (int kill = 0; kill < 5; ++kill) {  // killed 5 times after writing step 3
          ResultsWriter w = ResultsWriter::open(p);
          w.set_scalars(w.append(0.03, big), {{"step", 99}});
          w.truncate_after(0.025);                              // the resume drops it
          w.set_scalars(w.append(0.025, big), {{"step", 98}});  // a step the resume wrote
          w.truncate_after(0.021);
        }
      }
      ResultsWriter w = ResultsWriter::open(p);
      w.set_scalars(w.append(0.01 * k, big), {{"step", k}});
      w.flush();
    }
  };
  write(dir / "straight.h5", false);
  write(dir / "resumed.h5", true);
  compact_results(dir / "resumed.h5");
  const double straight = double(fs::file_size(dir / "straight.h5")),
               compacted = double(fs::file_size(dir / "resumed.h5"));
  EXPECT_LT(compacted, 1.02 * straight) << "dropped steps not reclaimed";
  ResultsReader r(dir / "resumed.h5");
  ASSERT_EQ(r.steps(), 4u);
  EXPECT_DOUBLE_EQ(r.times()[3], 0.03);
  EXPECT_EQ(r.scalars(3)["step"], 3);
  EXPECT_EQ(r.step(2).body("fluid").at("position").real, f.at("position").real);
  fs::remove_all(dir);
}
