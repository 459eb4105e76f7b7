// Binding: a parameter declared once is in the schema (unit, default, range, doc) and read into
// its struct field in SI; defaults that drift from the struct's are named.
#include <gtest/gtest.h>

#include "valvesph/core/schema_binding.hpp"

namespace vsph {
namespace {

struct Inner {
  double length = 2e-3;  // m
};
struct Options {
  double pressure = 100.0 * 133.322387415;  // Pa (100 mmHg)
  long long count = 3;
  bool on = true;
  std::string mode = "a";
  Inner inner;
};

Binding<Options> make_binding() {
  Binding<Options> b("test options");
  b.number("pressure", "mmHg", 100.0, 0.0, 300.0, "a pressure", &Options::pressure)
      .integer("count", 3, 1, 10, "a count", &Options::count)
      .boolean("on", true, "a switch", &Options::on)
      .string("mode", "a", "a mode", {"a", "b"}, &Options::mode)
      .number("length", "mm", 2.0, 0.0, 10.0, "a nested length",
              [](Options& o) -> double& { return o.inner.length; });
  b.schema().number("unbound", "s", 1.0, 0.0, 2.0, "read by its owner");
  return b;
}

TEST(SchemaBinding, ReadsEachValueIntoItsFieldInSi) {
  const Binding<Options> b = make_binding();
  const Config c = b.shared()->load(
      json{{"pressure", 50.0}, {"count", 7}, {"on", false}, {"mode", "b"}, {"length", 4.0}}, "t");
  Options o;
  b.read(c, o);
  EXPECT_NEAR(o.pressure, 50.0 * 133.322387415, 1e-9);
  EXPECT_EQ(o.count, 7);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.mode, "b");
  EXPECT_DOUBLE_EQ(o.inner.length, 4e-3);
  // Declared in the schema with the rest: range checks and help apply.
  EXPECT_THROW(b.shared()->load(json{{"count", 11}}, "t"), Error);
  EXPECT_NE(b.shared()->help().find("a nested length"), std::string::npos);
  EXPECT_NE(b.shared()->find("unbound"), nullptr);
}

TEST(SchemaBinding, NamesTheFieldsWhoseDefaultDrifted) {
  const Binding<Options> b = make_binding();
  EXPECT_TRUE(b.differing_defaults(Options{}).empty());
  Options o;
  o.count = 4;
  o.inner.length = 2.5e-3;
  o.mode = "b";
  EXPECT_EQ(b.differing_defaults(o), (std::vector<std::string>{"count", "mode", "length"}));
}

}  // namespace
}  // namespace vsph
