#pragma once
// The strict YAML reading shared by the protocol configurations (angle of repose, triaxial):
// one map read key by key, every error a std::invalid_argument "<file>: <key path>: <reason>",
// and finish() refusing the keys nobody asked for, with the valid ones listed. (The world
// configuration, io/config, has its own reader with line numbers and nearest-key suggestions.)
#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "material/material.hpp"

namespace regolith {

class YamlSection {
 public:
  // path: the key path of this map ("" at the top level); file: named first in every error
  YamlSection(const YAML::Node& n, std::string path, std::string file);
  [[noreturn]] void fail(const std::string& field, const std::string& what) const;
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  // The node under key (null when absent), key counted as read.
  YAML::Node raw(const std::string& key);
  // Each reader leaves v as it is when the key is absent or null.
  void num(const std::string& key, double& v);  // a finite number
  void str(const std::string& key, std::string& v);
  // An integer that fits Int (a value written as a float, 3e3, is accepted when integral).
  template <class Int>
  void integer(const std::string& key, Int& v) {
    long long x = 0;
    if (!read_integer(key, x)) return;
    if (std::is_unsigned<Int>::value && x < 0) fail(field(key), "expected a non-negative integer");
    if (x < (long long)std::numeric_limits<Int>::min() ||
        (x > 0 && (unsigned long long)x > (unsigned long long)std::numeric_limits<Int>::max()))
      fail(field(key), "integer out of range");
    v = Int(x);
  }
  YamlSection sub(const std::string& key) { return YamlSection(raw(key), field(key), file_); }
  void finish() const;

 private:
  bool read_integer(const std::string& key, long long& x);
  YAML::Node node_;
  std::string path_, file_;
  std::vector<std::string> valid_;
};

// A number as text: by default the shortest text that reads back as the same double (0.03, not
// 0.029999999999999999; an exponent always with a point, 1.0e-05, so that YAML 1.1 readers take
// it for a float); digits > 0: that many significant digits (messages). Infinities and NaN as
// YAML spells them (.inf, -.inf, .nan).
std::string number_text(double v, int digits = 0);

// root[a][b]...[z] = value for the dotted path "a.b...z" (a command line's --set), creating the
// maps on the way; an empty key or a step through a non-map is an error naming `what path`.
void set_dotted_path(YAML::Node root, const std::string& path, const std::string& value,
                     const std::string& what = "--set");

// The material and interaction maps of the protocol configurations, read and written alike.
void read_material(YamlSection s, Material& m);
void read_interaction(YamlSection s, Interaction& x);
void emit_material(YAML::Emitter& e, const Material& m);          // a flow map
void emit_interaction(YAML::Emitter& e, const Interaction& x);    // a flow map

}  // namespace regolith
