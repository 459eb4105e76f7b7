#include <gtest/gtest.h>

#include <fstream>

#include "valvesph/core/hash.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/version.hpp"

using namespace vsph;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vsph_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

}  // namespace

TEST(Hash, KnownSha256) {
  // FIPS 180-2 test vector.
  EXPECT_EQ(sha256_string("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  fs::path d = fresh_dir("hash");
  write(d / "a.txt", "abc");
  EXPECT_EQ(sha256_file(d / "a.txt"), sha256_string("abc"));
  fs::remove_all(d);
}

TEST(Manifest, RoundTripAndSkipRule) {
  fs::path d = fresh_dir("manifest");
  fs::path in = d / "input.nii";
  write(in, "label map bytes");
  fs::path stage = d / "segmentation";
  fs::create_directories(stage);
  write(stage / "landmarks.json", "{}");

  json config = {{"segmentation", {{"smoothing", 10}}}};
  auto inputs = hash_inputs({{input_key(in, stage, d / "case.json", false), in}});
  EXPECT_FALSE(decide_skip(stage, tool_version(), config, inputs).skip);  // no manifest yet

  Manifest m;
  m.stage = "segmentation";
  m.tool_version = tool_version();
  m.inputs = inputs;
  m.config = config;
  m.config_hash = config_hash(config);
  m.status = "ok";
  m.outputs = hash_outputs(stage);
  m.write(stage);
  auto back = Manifest::read(stage);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->to_json(), m.to_json());
  EXPECT_EQ(back->outputs.size(), 1u);

  EXPECT_TRUE(decide_skip(stage, tool_version(), config, inputs).skip);
  // Any change reruns: config, tool version, input content, output tampering.
  json config2 = {{"segmentation", {{"smoothing", 11}}}};
  EXPECT_EQ(decide_skip(stage, tool_version(), config2, inputs).reason, "configuration changed");
  EXPECT_FALSE(decide_skip(stage, "9.9.9", config, inputs).skip);
  write(in, "another label map");
  auto inputs2 = hash_inputs({{input_key(in, stage, d / "case.json", false), in}});
  EXPECT_EQ(decide_skip(stage, tool_version(), config, inputs2).reason,
            "input changed: case:input.nii");
  write(stage / "landmarks.json", "{\"edited\": 1}");
  EXPECT_EQ(decide_skip(stage, tool_version(), config, inputs).reason,
            "output modified: landmarks.json");
  fs::remove_all(d);
}

TEST(Manifest, ConfigHashIgnoresKeyOrder) {
  json a = json::parse(R"({"b": 1, "a": {"y": 2, "x": 3}})");
  json b = json::parse(R"({"a": {"x": 3, "y": 2}, "b": 1})");
  EXPECT_EQ(config_hash(a), config_hash(b));
  EXPECT_NE(config_hash(a), config_hash(json::parse(R"({"b": 2, "a": {"y": 2, "x": 3}})")));
}
