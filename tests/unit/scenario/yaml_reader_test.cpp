// The generic strict-YAML reader (also used for suite files): typed getters, ranges, key
// checks and the locations in their messages.
#include <gtest/gtest.h>

#include <string>

#include "occnav/scenario/yaml_reader.hpp"

using namespace occnav;

namespace {

// The message of the InputError `f` throws.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace

TEST(YamlReader, TypedGettersReadValues) {
  const YamlDocument doc = parse_yaml_text(
      "a: 1.5\nb: -3\nc: true\nd: hello\ne: [1, 2]\nf: [0.5, 1e3, -2]\ng: 18446744073709551615\nh: +4\n", "t.yaml");
  const YamlValue r = doc.root();
  EXPECT_EQ(r.require("a").as_double(), 1.5);
  EXPECT_EQ(r.require("b").as_int(), -3);
  EXPECT_TRUE(r.require("c").as_bool());
  EXPECT_EQ(r.require("d").as_string(), "hello");
  EXPECT_EQ(r.require("e").as_vec2(), (Vec2{1.0, 2.0}));
  EXPECT_EQ(r.require("f").as_double_list(), (std::vector<double>{0.5, 1000.0, -2.0}));
  EXPECT_EQ(r.require("g").as_uint64(), 18446744073709551615ull);
  EXPECT_EQ(r.require("h").as_double(), 4.0);
  EXPECT_FALSE(r.find("zzz").has_value());
  EXPECT_EQ(r.require("f").elements()[1].key_path(), "f[1]");
}

TEST(YamlReader, LocationsAreOneBased) {
  const YamlDocument doc = parse_yaml_text("top:\n  inner: [1, 22]\n", "t.yaml");
  const YamlValue v = doc.root().require("top").require("inner").elements()[1];
  const SourceLocation w = v.where();
  EXPECT_EQ(w.file, "t.yaml");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 14);  // "  inner: [1, 22]": "22" starts at column 14
  EXPECT_EQ(w.key_path, "top.inner[1]");
  EXPECT_EQ(v.text(), "22");
}

TEST(YamlReader, RangeMessagesGiveTheBoundsAndTheValue) {
  const YamlDocument doc = parse_yaml_text("rate: 0\n", "t.yaml");
  EXPECT_EQ(error_of([&] { doc.root().require("rate").as_double(NumberRange::positive(100, "Hz")); }),
            "t.yaml:1:7: key 'rate': must be in (0, 100] Hz, got 0");
}

TEST(YamlReader, TypeErrors) {
  const YamlDocument doc =
      parse_yaml_text("q: \"1\"\nw: yes\nn: .inf\nl: [1, 2, 3]\ni: 2.5\nm: {a: 1}\nu: -1\ns: [a]\nz:\n", "t.yaml");
  const YamlValue r = doc.root();
  EXPECT_EQ(error_of([&] { r.require("q").as_double(); }),
            "t.yaml:1:4: key 'q': expected a number, got a string \"1\" (remove the quotes)");
  EXPECT_EQ(error_of([&] { r.require("w").as_bool(); }), "t.yaml:2:4: key 'w': expected true or false, got yes");
  EXPECT_EQ(error_of([&] { r.require("n").as_double(); }), "t.yaml:3:4: key 'n': expected a finite number, got .inf");
  EXPECT_EQ(error_of([&] { r.require("l").as_vec2(); }),
            "t.yaml:4:4: key 'l': expected a list of two numbers [a, b], got a list [1, 2, 3]");
  EXPECT_NE(error_of([&] { r.require("i").as_int(); }).find("expected an integer"), std::string::npos);
  EXPECT_EQ(error_of([&] { r.require("m").as_string(); }), "t.yaml:6:4: key 'm': expected a string, got a map {a: 1}");
  EXPECT_NE(error_of([&] { r.require("u").as_uint64(); }).find("must be a non-negative integer, got -1"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { r.require("s").as_double_list(); }), "t.yaml:8:5: key 's[0]': expected a number, got a");
  // An empty value is reported at its key (yaml-cpp marks it at the next line).
  EXPECT_EQ(error_of([&] { r.require("z").as_double(); }),
            "t.yaml:9:1: key 'z': expected a number, got an empty value (null)");
}

TEST(YamlReader, CheckKeysRejectsUnknownAndDuplicateKeys) {
  const YamlDocument doc = parse_yaml_text("sim:\n  pysics_rate: 100\n", "t.yaml");
  EXPECT_EQ(error_of([&] { doc.root().require("sim").check_keys({"physics_rate", "control_rate"}); }),
            "t.yaml:2:3: key 'sim.pysics_rate': unknown key 'pysics_rate' (did you mean 'physics_rate'?); "
            "allowed keys in 'sim': physics_rate, control_rate");
  const YamlDocument dup = parse_yaml_text("a: 1\nb: 2\na: 3\n", "t.yaml");
  EXPECT_EQ(error_of([&] { dup.root().check_keys({"a", "b"}); }),
            "t.yaml:3:1: key 'a': duplicate key 'a' (first given on line 1)");
  // Far from every allowed key: no suggestion.
  const YamlDocument far = parse_yaml_text("banana: 1\n", "t.yaml");
  const std::string m = error_of([&] { far.root().check_keys({"name", "seed"}); });
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
}

TEST(YamlReader, ClosestMatch) {
  EXPECT_EQ(closest_match("wheelbse", {"width", "wheelbase", "length"}), "wheelbase");
  EXPECT_EQ(closest_match("Length", {"width", "length"}), "length");  // case only
  EXPECT_EQ(closest_match("xyz", {"width", "length"}), "");
}

TEST(YamlReader, FormatNumberIsShortestAndExact) {
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(100.0), "100");
  EXPECT_EQ(format_number(-0.8), "-0.8");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(format_number(third)), third);
}

TEST(YamlReader, NumberRangeDescriptions) {
  EXPECT_EQ(NumberRange::positive(10, "m").describe(), "in (0, 10] m");
  EXPECT_EQ(NumberRange::closed(-1, 1).describe(), "in [-1, 1]");
  EXPECT_EQ(NumberRange{}.describe(), "finite");
  EXPECT_TRUE(NumberRange::positive(10).contains(10.0));
  EXPECT_FALSE(NumberRange::positive(10).contains(0.0));
}

TEST(YamlReader, StructuralLimits) {
  std::string deep = "a: ";
  for (int i = 0; i < 70; ++i) deep += "[";
  for (int i = 0; i < 70; ++i) deep += "]";
  const std::string m = error_of([&] { (void)parse_yaml_text(deep + "\n", "d.yaml"); });
  // The root map is level 1 and the k-th list level k + 1, so the 64th list is the first too
  // deep; "a: " is 3 characters, so the k-th '[' is at column 3 + k = 67, and its key path is
  // "a" followed by 63 "[0]".
  std::string path = "a";
  for (int i = 0; i < 63; ++i) path += "[0]";
  EXPECT_EQ(m, "d.yaml:1:67: key '" + path + "': nesting deeper than 64 levels");
  EXPECT_NE(error_of([&] { (void)parse_yaml_text("a: 1\n---\nb: 2\n", "m.yaml"); }).find("m.yaml:3:1:"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)parse_yaml_text(std::string(kMaxInputBytes + 1, ' '), "big.yaml"); })
                .find("big.yaml: input is 16777217 bytes"),
            std::string::npos);
}
