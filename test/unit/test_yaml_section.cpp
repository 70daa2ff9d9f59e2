// The strict YAML section reader of the protocol configurations (io/yaml_section): values read
// as typed, absent keys keep their defaults, and every mistake names the file and the key path.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "io/yaml_section.hpp"

using namespace regolith;

namespace {

// The message of the std::invalid_argument that reading `yaml` with `read` raises ("" if none).
template <class Read>
std::string error_of(const std::string& yaml, Read read) {
  try {
    YamlSection s(YAML::Load(yaml), "", "cfg.yaml");
    read(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(YamlSection, ReadsTypedValuesAndKeepsDefaultsOfAbsentKeys) {
  YamlSection s(YAML::Load("a: 2.5\nn: 3e3\nname: basalt\nsub: {k: -4}\nnull_key: ~"), "", "cfg.yaml");
  double a = 0, absent = 7, nk = 9;
  std::uint64_t n = 0;
  std::string name;
  int k = 0;
  s.num("a", a);
  s.num("absent", absent);
  s.num("null_key", nk);
  s.integer("n", n);
  s.str("name", name);
  YamlSection sub = s.sub("sub");
  sub.integer("k", k);
  sub.finish();
  s.finish();
  EXPECT_EQ(a, 2.5);
  EXPECT_EQ(absent, 7);
  EXPECT_EQ(nk, 9);
  EXPECT_EQ(n, 3000u);  // an integral value written as a float
  EXPECT_EQ(name, "basalt");
  EXPECT_EQ(k, -4);
}

TEST(YamlSection, EveryMistakeNamesTheFileAndTheKeyPath) {
  auto num = [](const char* key) { return [key](YamlSection& s) { double v = 0; s.sub("g").num(key, v); }; };
  EXPECT_EQ(error_of("g: {x: abc}", num("x")), "cfg.yaml: g.x: expected a number, got 'abc'");
  EXPECT_EQ(error_of("g: {x: .nan}", num("x")), "cfg.yaml: g.x: must be a finite number (got .nan)");
  EXPECT_EQ(error_of("g: {x: .inf}", num("x")), "cfg.yaml: g.x: must be a finite number (got .inf)");
  EXPECT_EQ(error_of("g: {x: 1e999}", num("x")), "cfg.yaml: g.x: must be a finite number (got 1e999)");
  EXPECT_EQ(error_of("g: {x: [1]}", num("x")), "cfg.yaml: g.x: expected a number");
  EXPECT_EQ(error_of("g: 3", num("x")), "cfg.yaml: g: must be a map");

  auto u64 = [](YamlSection& s) { std::uint64_t v = 0; s.integer("n", v); };
  auto i8 = [](YamlSection& s) { std::int8_t v = 0; s.integer("n", v); };
  EXPECT_EQ(error_of("n: -1", u64), "cfg.yaml: n: expected a non-negative integer");
  EXPECT_EQ(error_of("n: 2.5", u64), "cfg.yaml: n: expected an integer, got '2.5'");
  EXPECT_EQ(error_of("n: 300", i8), "cfg.yaml: n: integer out of range");
  EXPECT_EQ(error_of("n: -100", i8), "");

  auto unknown = [](YamlSection& s) {
    double a = 0, b = 0;
    s.num("a", a);
    s.num("b", b);
    s.finish();
  };
  EXPECT_EQ(error_of("a: 1\nc: 2", unknown), "cfg.yaml: c: unknown key (valid here: a, b)");
}

TEST(YamlSection, MaterialsAndInteractionsRoundTripExactly) {
  Material m;
  m.name = "JSC-1A";
  m.density = 2900.0 / 3.0;  // not a short decimal: the text must carry all 17 digits
  m.youngs_modulus = 4.5e7;
  m.poisson_ratio = 0.3;
  Interaction x;
  x.friction = 0.1 + 0.2;
  x.surface_energy = 0.01;
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "m" << YAML::Value;
  emit_material(e, m);
  e << YAML::Key << "x" << YAML::Value;
  emit_interaction(e, x);
  e << YAML::EndMap;
  YamlSection s(YAML::Load(e.c_str()), "", "");
  Material m2;
  Interaction x2;
  read_material(s.sub("m"), m2);
  read_interaction(s.sub("x"), x2);
  s.finish();
  EXPECT_EQ(m2.name, m.name);
  EXPECT_EQ(m2.density, m.density);
  EXPECT_EQ(m2.youngs_modulus, m.youngs_modulus);
  EXPECT_EQ(m2.poisson_ratio, m.poisson_ratio);
  EXPECT_EQ(x2.friction, x.friction);
  EXPECT_EQ(x2.surface_energy, x.surface_energy);
  EXPECT_EQ(x2.restitution, x.restitution);
  // a typo inside a material is refused with its path
  EXPECT_EQ(error_of("m: {name: a, densty: 3}", [](YamlSection& t) { Material q; read_material(t.sub("m"), q); }),
            "cfg.yaml: m.densty: unknown key (valid here: name, density, youngs_modulus, poisson_ratio)");
}

TEST(YamlSection, NumberTextSpellsInfinitiesAsYamlDoes) {
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-.inf");
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), ".nan");
  EXPECT_EQ(number_text(0.1, 3), "0.1");
  EXPECT_EQ(number_text(0.03), "0.03");     // the shortest text that reads back exactly
  EXPECT_EQ(number_text(1e-5), "1.0e-05");  // an exponent with a point: a float to YAML 1.1 too
  EXPECT_EQ(number_text(2e11), "2.0e+11");
  EXPECT_EQ(number_text(4.5e7), "4.5e+07");
  EXPECT_EQ(std::stod(number_text(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(std::stod(number_text(0.1 + 0.2)), 0.1 + 0.2);
}

TEST(YamlSection, DottedPathsSetNestedKeysAndRefuseEmptyOnes) {
  YAML::Node root = YAML::Load("geometry: {plate_diameter: 0.1}\nmethod: funnel");
  set_dotted_path(root, "geometry.lift_speed", "0.02");
  set_dotted_path(root, "particles.count", "500");  // maps made on the way
  EXPECT_EQ(root["geometry"]["lift_speed"].as<std::string>(), "0.02");
  EXPECT_EQ(root["geometry"]["plate_diameter"].as<double>(), 0.1);
  EXPECT_EQ(root["particles"]["count"].as<int>(), 500);
  auto error_of_path = [&](const std::string& path) {
    try {
      set_dotted_path(root, path, "1");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of_path("geometry..x"), "--set geometry..x: empty key in the path");
  EXPECT_EQ(error_of_path("geometry."), "--set geometry.: empty key in the path");
  EXPECT_EQ(error_of_path(""), "--set : empty key in the path");
  EXPECT_EQ(error_of_path("method.x"), "--set method.x: 'method' is not a map");
}
