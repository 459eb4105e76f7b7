#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/config.hpp"

using namespace vsph;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<Schema> particles_schema() {
  auto s = Schema::make("particles");
  s->number("spacing_mm", "mm", 0.5, 0.05, 5.0, "particle spacing")
      .integer("layers", 3, 1, 9, "layers through the thickness")
      .boolean("chordae_particles", false, "chords as particle chains")
      .string("profile", "parabolic", "inlet profile", {"plug", "parabolic", "womersley"})
      .numbers("thickness_mm", "mm", {0.69, 0.51}, 0.1, 5.0, "per-leaflet thickness");
  auto item = Schema::make("opening");
  item->string("name", "", "opening name").required().number("diameter_mm", "mm", 20, 1, 60, "d");
  s->section_list("openings", item, "aortic openings");
  auto sub = Schema::make("chordae");
  sub->integer("count", 156, 0, 1000, "number of chords");
  s->section("chordae", sub, "chordae tendineae");
  return s;
}

std::string error_of(const json& j) {
  try {
    particles_schema()->load(j, "particles");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsAndSi) {
  Config c = particles_schema()->load(json::object(), "particles");
  EXPECT_DOUBLE_EQ(c.number("spacing_mm"), 0.5);
  EXPECT_DOUBLE_EQ(c.si("spacing_mm"), 0.0005);
  EXPECT_EQ(c.integer("layers"), 3);
  EXPECT_EQ(c.string("profile"), "parabolic");
  EXPECT_EQ(c.numbers_si("thickness_mm")[1], 0.00051);
  EXPECT_EQ(c.section("chordae").integer("count"), 156);
  EXPECT_TRUE(c.sections("openings").empty());
}

TEST(Config, UnknownKeyNamesPath) {
  EXPECT_EQ(error_of({{"spacnig_mm", 0.3}}),
            "particles.spacnig_mm: unknown key (see --help for the parameters)");
  EXPECT_EQ(error_of({{"chordae", {{"cout", 3}}}}),
            "particles.chordae.cout: unknown key (see --help for the parameters)");
}

TEST(Config, AMovedKeyNamesWhereItIsNow) {
  auto s = Schema::make("test");
  s->number("spacing", "mm", 1.0, 0.1, 10.0, "spacing").moved("dp", "particles.spacing_mm");
  try {
    s->load(json{{"dp", 2.0}}, "particles");
    FAIL() << "accepted a moved key";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "particles.dp: this key is gone; set particles.spacing_mm instead");
  }
  EXPECT_NO_THROW(s->load(json{{"spacing", 2.0}}, "particles"));
  EXPECT_THROW(s->moved("spacing", "x"), Error);  // a declared key cannot be moved
}

TEST(Config, WrongTypeNamesPath) {
  EXPECT_EQ(error_of({{"spacing_mm", "0.3"}}), "particles.spacing_mm: expected a number, got \"0.3\"");
  EXPECT_EQ(error_of({{"layers", 2.5}}), "particles.layers: expected an integer, got 2.5");
  EXPECT_EQ(error_of({{"chordae_particles", 1}}),
            "particles.chordae_particles: expected true or false, got 1");
  EXPECT_EQ(error_of({{"profile", "square"}}),
            "particles.profile: \"square\" is not one of plug, parabolic, womersley");
}

TEST(Config, OutOfRangeNamesPath) {
  EXPECT_EQ(error_of({{"spacing_mm", 0.01}}), "particles.spacing_mm: 0.01 is below the minimum 0.05");
  EXPECT_EQ(error_of({{"layers", 12}}), "particles.layers: 12 is above the maximum 9");
  EXPECT_EQ(error_of({{"thickness_mm", {0.5, 9.0}}}),
            "particles.thickness_mm[1]: 9 is above the maximum 5");
}

TEST(Config, ListsOfSectionsValidateEachItem) {
  EXPECT_EQ(error_of({{"openings", {{{"name", "inlet"}}, {{"diameter_mm", 3}}}}}),
            "particles.openings[1].name: required key is missing");
  Config c = particles_schema()->load({{"openings", {{{"name", "inlet"}}}}}, "particles");
  EXPECT_DOUBLE_EQ(c.sections("openings")[0].si("diameter_mm"), 0.02);
}

TEST(Config, HelpListsEveryParameter) {
  std::string h = particles_schema()->help("particles.");
  for (const char* name : {"particles.spacing_mm (number, mm) default 0.5 range [0.05, 5]",
                           "particles.layers", "particles.profile", "particles.chordae.count",
                           "particles.openings[].name"})
    EXPECT_NE(h.find(name), std::string::npos) << name << "\n" << h;
}

TEST(Config, ResolvedValuesEchoEveryParameter) {
  Config c = particles_schema()->load({{"layers", 5}}, "particles");
  EXPECT_EQ(c.values().at("layers"), 5);
  EXPECT_TRUE(c.values().contains("spacing_mm"));
  EXPECT_TRUE(c.values().at("chordae").contains("count"));
}

TEST(Config, IntegerBeyondExactDoublesIsRefused) {
  auto s = Schema::make("counts");
  s->integer("steps", 1, 0, std::nullopt, "steps (no upper bound)");
  try {
    s->load({{"steps", 1e30}}, "solver");
    FAIL() << "1e30 accepted as an integer";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "solver.steps: 1e+30 is too large for an integer");
  }
}

TEST(Config, LargeWrongValuesAreQuotedInOneShortLine) {
  const std::string e = error_of({{"spacing_mm", std::vector<double>(100000, 0.5)}});
  EXPECT_EQ(e.rfind("particles.spacing_mm: expected a number, got [0.5,0.5,", 0), 0u) << e;
  EXPECT_LT(e.size(), 120u);
  EXPECT_EQ(e.substr(e.size() - 3), "...");
}

namespace {

// The one-line error read_json_file gives for `text`, or "" if it parses.
std::string json_file_error(const std::string& text) {
  const fs::path f = fs::temp_directory_path() / ("vsph_json_" + std::to_string(::getpid()));
  std::ofstream(f) << text;
  std::string msg;
  try {
    read_json_file(f.string());
  } catch (const Error& e) {
    msg = e.what();
  }
  fs::remove(f);
  return msg.empty() ? msg : msg.substr(f.string().size());  // the file name comes first
}

}  // namespace

TEST(JsonFile, NumbersBeyondDoubleNameTheFile) {
  EXPECT_EQ(json_file_error(R"({"particles": {"spacing_mm": 1e400}})"),
            ": invalid JSON: number overflow parsing '1e400'");
  // An integer too large even for a double: quoted, but cut to one short line.
  const std::string e = json_file_error("{\"n\": " + std::string(400, '9') + "}");
  EXPECT_EQ(e.rfind(": invalid JSON: number overflow parsing '999", 0), 0u) << e;
  EXPECT_LT(e.size(), 200u);
  EXPECT_EQ(json_file_error(R"({"id": )").rfind(": invalid JSON: parse error at line 1, column", 0),
            0u);
}

TEST(JsonFile, DeepNestingIsRefusedWhileParsing) {
  // 200,000 levels overflowed the stack of the recursive copy and dump (a segfault).
  const int deep = 200000;
  EXPECT_EQ(json_file_error(std::string(deep, '[') + std::string(deep, ']')),
            ": invalid JSON: nested deeper than 64 levels");
  std::string objects;
  for (int i = 0; i < deep; ++i) objects += "{\"a\":";
  objects += "1" + std::string(deep, '}');
  EXPECT_EQ(json_file_error(objects), ": invalid JSON: nested deeper than 64 levels");
  // The limit itself is fine.
  EXPECT_EQ(json_file_error(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']')), "");
  EXPECT_NE(
      json_file_error(std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']')),
      "");
}
