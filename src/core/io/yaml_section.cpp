#include "io/yaml_section.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace regolith {

YamlSection::YamlSection(const YAML::Node& n, std::string path, std::string file)
    : node_(n), path_(std::move(path)), file_(std::move(file)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_.empty() ? "(top level)" : path_, "must be a map");
}

void YamlSection::fail(const std::string& field, const std::string& what) const {
  throw std::invalid_argument((file_.empty() ? "" : file_ + ": ") + field + ": " + what);
}

YAML::Node YamlSection::raw(const std::string& key) {
  valid_.push_back(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

void YamlSection::num(const std::string& key, double& v) {
  const YAML::Node n = raw(key);
  if (!n || n.IsNull()) return;
  if (!n.IsScalar()) fail(field(key), "expected a number");
  const std::string s = n.Scalar();
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  const bool parsed = !s.empty() && end && *end == '\0';
  std::string low = s;
  for (auto& c : low) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (!parsed) {
    if (low == ".nan" || low == ".inf" || low == "-.inf" || low == "+.inf")
      fail(field(key), "must be a finite number (got " + s + ")");
    fail(field(key), "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(x)) fail(field(key), "must be a finite number (got " + s + ")");
  v = x;
}

bool YamlSection::read_integer(const std::string& key, long long& x) {
  const YAML::Node n = raw(key);
  if (!n || n.IsNull()) return false;
  if (!n.IsScalar()) fail(field(key), "expected an integer");
  const std::string s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  x = std::strtoll(s.c_str(), &end, 10);
  if (!s.empty() && end && *end == '\0' && errno != ERANGE) return true;
  char* e2 = nullptr;  // an integral value written as a float (3e3)
  const double d = std::strtod(s.c_str(), &e2);
  if (s.empty() || !e2 || *e2 != '\0' || !std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 9e15)
    fail(field(key), "expected an integer, got '" + s + "'");
  x = (long long)d;
  return true;
}

void YamlSection::str(const std::string& key, std::string& v) {
  const YAML::Node n = raw(key);
  if (!n || n.IsNull()) return;
  if (!n.IsScalar()) fail(field(key), "expected a string");
  v = n.Scalar();
}

void YamlSection::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (std::find(valid_.begin(), valid_.end(), k) == valid_.end()) {
      std::string list;
      for (const auto& v : valid_) list += (list.empty() ? "" : ", ") + v;
      fail(field(k), "unknown key (valid here: " + list + ")");
    }
  }
}

std::string number_text(double v, int digits) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  if (digits <= 0) {
    char b[40];
    const auto r = std::to_chars(b, b + sizeof b, v);
    std::string t(b, r.ptr);
    // YAML 1.1 readers (PyYAML, which the plotting scripts use) take a number with an exponent
    // for a float only when it has a point: 1e-05 -> 1.0e-05
    const auto e = t.find('e');
    if (e != std::string::npos && t.find('.') == std::string::npos) t.insert(e, ".0");
    return t;
  }
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void set_dotted_path(YAML::Node root, const std::string& path, const std::string& value, const std::string& what) {
  std::vector<std::string> parts;
  std::size_t a = 0;
  while (true) {  // every piece between dots, including empty ones (a leading, doubled or trailing dot)
    const std::size_t b = path.find('.', a);
    parts.push_back(path.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (parts.back().empty()) throw std::invalid_argument(what + " " + path + ": empty key in the path");
    if (b == std::string::npos) break;
    a = b + 1;
  }
  YAML::Node cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = cur[parts[i]];
    if (next && !next.IsNull() && !next.IsMap())
      throw std::invalid_argument(what + " " + path + ": '" + parts[i] + "' is not a map");
    if (!next || next.IsNull()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    cur.reset(cur[parts[i]]);
  }
  cur[parts.back()] = value;
}

void read_material(YamlSection s, Material& m) {
  s.str("name", m.name);
  s.num("density", m.density);
  s.num("youngs_modulus", m.youngs_modulus);
  s.num("poisson_ratio", m.poisson_ratio);
  s.finish();
}

void read_interaction(YamlSection s, Interaction& x) {
  s.num("restitution", x.restitution);
  s.num("friction", x.friction);
  s.num("rolling_friction", x.rolling_friction);
  s.num("tangential_stiffness_ratio", x.tangential_stiffness_ratio);
  s.num("hysteretic_lambda", x.hysteretic_lambda);
  s.num("surface_energy", x.surface_energy);
  s.num("adhesive_distance", x.adhesive_distance);
  s.num("adhesive_force_fraction", x.adhesive_force_fraction);
  s.finish();
}

void emit_material(YAML::Emitter& e, const Material& m) {
  e << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << m.name;
  e << YAML::Key << "density" << YAML::Value << number_text(m.density);
  e << YAML::Key << "youngs_modulus" << YAML::Value << number_text(m.youngs_modulus);
  e << YAML::Key << "poisson_ratio" << YAML::Value << number_text(m.poisson_ratio);
  e << YAML::EndMap;
}

void emit_interaction(YAML::Emitter& e, const Interaction& x) {
  e << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "restitution" << YAML::Value << number_text(x.restitution);
  e << YAML::Key << "friction" << YAML::Value << number_text(x.friction);
  e << YAML::Key << "rolling_friction" << YAML::Value << number_text(x.rolling_friction);
  e << YAML::Key << "tangential_stiffness_ratio" << YAML::Value << number_text(x.tangential_stiffness_ratio);
  e << YAML::Key << "hysteretic_lambda" << YAML::Value << number_text(x.hysteretic_lambda);
  e << YAML::Key << "surface_energy" << YAML::Value << number_text(x.surface_energy);
  e << YAML::Key << "adhesive_distance" << YAML::Value << number_text(x.adhesive_distance);
  e << YAML::Key << "adhesive_force_fraction" << YAML::Value << number_text(x.adhesive_force_fraction);
  e << YAML::EndMap;
}

}  // namespace regolith
