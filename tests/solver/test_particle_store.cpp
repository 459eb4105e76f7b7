#include <gtest/gtest.h>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/particle_store.hpp"

using namespace vsph::solver;

TEST(ParticleStore, FieldsBodiesAndReorder) {
  ParticleStore s;
  int f = s.add_body("fluid", "fluid");
  int w = s.add_body("wall", "boundary");
  s.add_real("position", 3, "m");
  s.add_int("layer", 1, "1", {"wall"});
  s.append(w, 2);
  s.append(f, 3);
  double* x = s.real("position");
  for (size_t i = 0; i < 5; ++i) x[3 * i] = static_cast<double>(i);
  // Group by body: fluid (2,3,4) then wall (0,1), fluid reversed.
  s.reorder({4, 3, 2, 1, 0});
  EXPECT_EQ(s.body(f).begin, 0u);
  EXPECT_EQ(s.body(f).end, 3u);
  EXPECT_EQ(s.body(w).begin, 3u);
  EXPECT_EQ(s.body(w).end, 5u);
  EXPECT_DOUBLE_EQ(s.real("position")[0], 4.0);
  EXPECT_DOUBLE_EQ(s.real("position")[3 * 4], 0.0);
  // Reordering a store that is not grouped by body is an error.
  EXPECT_THROW(s.reorder({3, 0, 1, 2, 4}), vsph::Error);
  EXPECT_THROW(s.add_real("layer", 1, "1"), vsph::Error);
  EXPECT_THROW(s.real("nothing"), vsph::Error);
}

TEST(ParticleStore, RoundTripsParticleSet) {
  vsph::ParticleSet set;
  set.attributes["spacing"] = 0.001;
  auto& a = set.add_body("fluid", "fluid", 2);
  a.add("position", 3, "m").real = {1, 2, 3, 4, 5, 6};
  a.add("mass", 1, "kg").real = {0.5, 0.25};
  const std::vector<double> apos = a.at("position").real, amass = a.at("mass").real;
  auto& b = set.add_body("wall", "boundary", 1);
  b.add("position", 3, "m").real = {7, 8, 9};
  b.add("layer", 1, "1", true).ints = {2};
  ParticleStore s = ParticleStore::from_set(set);
  EXPECT_EQ(s.size(), 3u);
  EXPECT_TRUE(s.info("layer").integer);
  auto back = s.to_set();
  EXPECT_EQ(back.attributes["spacing"], 0.001);
  EXPECT_EQ(back.body("fluid").at("position").real, apos);
  EXPECT_EQ(back.body("fluid").at("mass").real, amass);
  EXPECT_FALSE(back.body("fluid").has("layer"));
  EXPECT_FALSE(back.body("wall").has("mass"));
  EXPECT_EQ(back.body("wall").at("layer").ints, std::vector<int32_t>{2});
  EXPECT_FALSE(back.body("wall").has(ParticleStore::kBodyField));
}
