#include "io/config.hpp"

#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include "geometry/cone_wall.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/mesh_wall.hpp"

namespace regolith {
namespace fs = std::filesystem;

std::string nearest_choice(const std::string& word, const std::vector<std::string>& choices) {
  // Optimal string alignment distance (Levenshtein plus adjacent transpositions), so "frcition"
  // finds "friction" as readily as "fricton".
  auto distance = [](const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t j = 1; j <= m; ++j) {
        const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    return d[n][m];
  };
  std::string best;
  std::size_t best_d = std::size_t(-1);
  for (const auto& c : choices) {
    std::size_t d = distance(word, c);
    // A key typed short ("youngs" for "youngs_modulus") is a prefix, not a far edit.
    if (word.size() >= 3 && c.compare(0, word.size(), word) == 0) d = std::min<std::size_t>(d, 1);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : "";
}

namespace {

struct Source {
  std::string file, dir;
};
using SourcePtr = std::shared_ptr<const Source>;

// A node with the key path that leads to it and the file it was read from.
struct Ctx {
  YAML::Node node;
  std::string path;
  SourcePtr src;
};

std::string location(const SourcePtr& s, const YAML::Mark& m) {
  std::string out = s->file;
  if (m.line >= 0) out += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  return out;
}

[[noreturn]] void fail_at(const SourcePtr& s, const YAML::Mark& m, const std::string& path,
                          const std::string& msg) {
  throw std::invalid_argument(location(s, m) + ": " + (path.empty() ? "" : path + ": ") + msg);
}
[[noreturn]] void fail(const Ctx& c, const std::string& msg) { fail_at(c.src, c.node.Mark(), c.path, msg); }

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at_index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string show(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

std::string list_words(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

YAML::Node load_yaml_file(const std::string& path, const std::string& named_as) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(named_as + ": cannot open '" + path + "'");
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

bool has(const Ctx& c, const char* key) {
  if (!c.node.IsMap()) return false;
  const YAML::Node& n = c.node;  // const: lookup must not insert
  const YAML::Node v = n[key];
  return v.IsDefined();
}

Ctx child(const Ctx& c, const char* key) {
  const YAML::Node& n = c.node;
  return {n[key], join(c.path, key), c.src};
}

// Where a mapping is expected a string names a file holding it (relative to the naming file).
Ctx mapping(const Ctx& c) {
  if (c.node.IsScalar()) {
    fs::path p = c.node.Scalar();
    if (p.is_relative()) p = fs::path(c.src->dir) / p;
    const std::string at = location(c.src, c.node.Mark()) + ": " + c.path;
    auto src = std::make_shared<Source>(Source{p.string(), p.parent_path().string()});
    YAML::Node root = load_yaml_file(p.string(), at);
    Ctx inc{root, c.path, src};
    if (!root.IsMap() && !root.IsNull()) fail(inc, "the file must hold a mapping, not " + show(root));
    return inc;
  }
  if (!c.node.IsMap() && !c.node.IsNull()) fail(c, "expected a mapping (or a file name), got " + show(c.node));
  return c;
}

// Rejects unknown or repeated keys; the message suggests the nearest valid one.
void keys(const Ctx& c, const std::vector<std::string>& allowed) {
  if (c.node.IsNull()) return;
  if (!c.node.IsMap()) fail(c, "expected a mapping, got " + show(c.node));
  std::set<std::string> seen;
  for (const auto& kv : c.node) {
    const YAML::Node& k = kv.first;
    const std::string key = k.IsScalar() ? k.Scalar() : "?";
    const std::string path = join(c.path, key);
    if (!k.IsScalar()) fail_at(c.src, k.Mark(), c.path, "keys must be plain names");
    if (!seen.insert(key).second) fail_at(c.src, k.Mark(), path, "key given twice");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string near = nearest_choice(key, allowed);
      fail_at(c.src, k.Mark(), path,
              "unknown key" + (near.empty() ? " (valid keys: " + list_words(allowed) + ")"
                                            : " (did you mean '" + near + "'?)"));
    }
  }
}

// ---- typed values. A check returns nullptr for a good value, else what is wrong with it.
using Check = const char* (*)(double);
const char* positive(double v) { return v > 0 ? nullptr : "must be > 0"; }
const char* non_negative(double v) { return v >= 0 ? nullptr : "must be >= 0"; }
const char* anything(double) { return nullptr; }

double scalar_real(const Ctx& v, Check check) {
  if (!v.node.IsScalar()) fail(v, "expected a number, got " + show(v.node));
  double x;
  try {
    x = v.node.as<double>();
  } catch (const YAML::Exception&) {
    fail(v, "expected a number, got " + show(v.node));
  }
  if (!std::isfinite(x)) fail(v, "must be a finite number, got " + show(v.node));
  if (const char* why = check(x)) fail(v, std::string(why) + ", got " + v.node.Scalar());
  return x;
}

double real(const Ctx& c, const char* key, double def, Check check = anything) {
  return has(c, key) ? scalar_real(child(c, key), check) : def;
}

long long integer(const Ctx& c, const char* key, long long def, long long lo, long long hi) {
  if (!has(c, key)) return def;
  const Ctx v = child(c, key);
  long long x;
  try {
    if (!v.node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    x = v.node.as<long long>();
  } catch (const YAML::Exception&) {
    fail(v, "expected a whole number, got " + show(v.node));
  }
  if (x < lo || x > hi)
    fail(v, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.node.Scalar());
  return x;
}

bool flag(const Ctx& c, const char* key, bool def) {
  if (!has(c, key)) return def;
  const Ctx v = child(c, key);
  try {
    if (v.node.IsScalar()) return v.node.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(v, "expected true or false, got " + show(v.node));
}

std::string text(const Ctx& c, const char* key, const std::string& def) {
  if (!has(c, key)) return def;
  const Ctx v = child(c, key);
  if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, "expected a name, got " + show(v.node));
  return v.node.Scalar();
}

std::string choice(const Ctx& c, const char* key, const std::string& def, const std::vector<std::string>& choices) {
  const std::string s = text(c, key, def);
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    const std::string near = nearest_choice(s, choices);
    fail(child(c, key), "'" + s + "' is not one of " + list_words(choices) +
                            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  return s;
}

Vec3 vec3_of(const Ctx& v) {
  if (!v.node.IsSequence() || v.node.size() != 3) fail(v, "expected a list [x, y, z], got " + show(v.node));
  Vec3 out;
  for (std::size_t k = 0; k < 3; ++k) out[k] = scalar_real({v.node[k], at_index(v.path, k), v.src}, anything);
  return out;
}

Vec3 vec3(const Ctx& c, const char* key, const Vec3& def) { return has(c, key) ? vec3_of(child(c, key)) : def; }

Vec3 direction(const Ctx& c, const char* key, const Vec3& def) {
  const Vec3 v = vec3(c, key, def);
  if (!(v.norm() > 0)) fail(child(c, key), "must be a non-zero vector");
  return v;
}

std::vector<Ctx> items(const Ctx& c) {
  if (!c.node.IsSequence()) fail(c, "expected a list, got " + show(c.node));
  std::vector<Ctx> out;
  for (std::size_t i = 0; i < c.node.size(); ++i) out.push_back({c.node[i], at_index(c.path, i), c.src});
  return out;
}

std::string where(const Ctx& c) { return location(c.src, c.node.Mark()) + ": " + c.path; }

// Rewrites a core validator's "<its prefix>.key: why" as "<file:line>: <path>.key: why", placing
// the line at the key when the node has it.
[[noreturn]] void rethrow_at(const Ctx& c, const std::invalid_argument& e) {
  std::string m = e.what();
  std::string key;
  const auto colon = m.find(": ");
  if (colon != std::string::npos) {
    const std::string head = m.substr(0, colon);
    const auto dot = head.rfind('.');
    key = dot == std::string::npos ? "" : head.substr(dot + 1);
    m = m.substr(colon + 2);
  }
  if (!key.empty() && has(c, key.c_str())) fail(child(c, key.c_str()), m);
  fail(c, m);
}

// ------------------------------------------------------------------------ sections

const std::vector<std::string> kInteractionKeys = {
    "restitution",         "friction",       "rolling_friction",  "tangential_stiffness_ratio",
    "hysteretic_lambda",   "surface_energy", "adhesive_distance", "adhesive_force_fraction"};

Interaction parse_interaction(const Ctx& c, const Interaction& base) {
  Interaction x = base;
  x.restitution = real(c, "restitution", x.restitution,
                       [](double v) -> const char* { return v > 0 && v <= 1 ? nullptr : "must lie in (0, 1]"; });
  x.friction = real(c, "friction", x.friction, non_negative);
  x.rolling_friction = real(c, "rolling_friction", x.rolling_friction, non_negative);
  x.tangential_stiffness_ratio = real(c, "tangential_stiffness_ratio", x.tangential_stiffness_ratio, positive);
  x.hysteretic_lambda = real(c, "hysteretic_lambda", x.hysteretic_lambda, [](double v) -> const char* {
    return v >= 0 && v <= 1 ? nullptr : "must lie in [0, 1]";
  });
  x.surface_energy = real(c, "surface_energy", x.surface_energy, non_negative);
  x.adhesive_distance = real(c, "adhesive_distance", x.adhesive_distance, non_negative);
  x.adhesive_force_fraction = real(c, "adhesive_force_fraction", x.adhesive_force_fraction, non_negative);
  return x;
}

MaterialConfig parse_material(const Ctx& c0, std::size_t index, const Interaction& base) {
  const Ctx c = mapping(c0);
  keys(c, {"name", "density", "youngs_modulus", "poisson_ratio", "interaction"});
  MaterialConfig m;
  m.where = where(c);
  m.material.name = text(c, "name", "material" + std::to_string(index));
  m.material.density = real(c, "density", m.material.density, positive);
  m.material.youngs_modulus = real(c, "youngs_modulus", m.material.youngs_modulus, positive);
  m.material.poisson_ratio = real(c, "poisson_ratio", m.material.poisson_ratio, [](double v) -> const char* {
    return v > -1 && v <= 0.5 ? nullptr : "must lie in (-1, 0.5]";
  });
  if (has(c, "interaction")) {
    const Ctx x = mapping(child(c, "interaction"));
    keys(x, kInteractionKeys);
    m.has_self_interaction = true;
    m.self_interaction = parse_interaction(x, base);
  }
  return m;
}

std::vector<std::string> slot_choices(Slot slot) {
  std::vector<std::string> v;
  for (const auto& row : sub_model_registry())
    if (row.slot == slot) v.push_back(row.name);
  return v;
}

ContactModelSpec parse_contact(const Ctx& c0) {
  const Ctx c = mapping(c0);
  keys(c, {"normal", "damping", "tangential", "rolling", "adhesion", "bond"});
  ContactModelSpec s;
  s.normal = choice(c, "normal", s.normal, slot_choices(Slot::Normal));
  s.damping = choice(c, "damping", s.damping, slot_choices(Slot::Damping));
  s.tangential = choice(c, "tangential", s.tangential, slot_choices(Slot::Tangential));
  s.rolling = choice(c, "rolling", s.rolling, slot_choices(Slot::Rolling));
  s.adhesion = choice(c, "adhesion", s.adhesion, slot_choices(Slot::Adhesion));
  s.bond = choice(c, "bond", s.bond, slot_choices(Slot::Bond));
  try {
    ContactModel check(s);  // combinations (e.g. JKR needs Hertz)
  } catch (const std::invalid_argument& e) {
    rethrow_at(c, e);
  }
  return s;
}

WallConfig parse_wall(const Ctx& c, std::size_t index, const std::vector<std::string>& materials) {
  static const std::vector<std::string> types = {"plane", "cylinder", "cone", "mesh"};
  if (!c.node.IsMap()) fail(c, "expected a mapping with a 'type', got " + show(c.node));
  if (!has(c, "type")) fail(c, "needs a 'type' (" + list_words(types) + ")");
  WallConfig w;
  w.type = choice(c, "type", "", types);
  std::vector<std::string> allowed = {"type", "name", "material", "enabled", "motion"};
  const std::map<std::string, std::vector<std::string>> specific = {
      {"plane", {"point", "normal", "extent"}},
      {"cylinder", {"axis_point", "axis", "radius", "inside", "z0", "z1"}},
      {"cone", {"axis_point", "axis", "z_bottom", "r_bottom", "z_top", "r_top", "inside"}},
      {"mesh", {"file", "scale", "translation", "cell_size"}}};
  for (const auto& k : specific.at(w.type)) allowed.push_back(k);
  keys(c, allowed);
  w.where = where(c);
  w.name = text(c, "name", w.type + std::to_string(index));
  w.material = text(c, "material", materials.front());
  if (std::find(materials.begin(), materials.end(), w.material) == materials.end()) {
    const std::string near = nearest_choice(w.material, materials);
    fail(child(c, "material"), "no material named '" + w.material + "' (materials: " + list_words(materials) + ")" +
                                   (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  w.enabled = flag(c, "enabled", true);
  auto required = [&](const char* key) {
    if (!has(c, key)) fail(c, "a " + w.type + " wall needs '" + key + "'");
  };
  if (w.type == "plane") {
    w.point = vec3(c, "point", w.point);
    w.normal = direction(c, "normal", w.normal);
    w.extent = real(c, "extent", 0, non_negative);
  } else if (w.type == "cylinder") {
    w.axis_point = vec3(c, "axis_point", w.axis_point);
    w.axis = direction(c, "axis", w.axis);
    required("radius");
    w.radius = real(c, "radius", 0, positive);
    w.inside = flag(c, "inside", true);
    w.z0 = real(c, "z0", w.z0);
    w.z1 = real(c, "z1", w.z1);
    if (!(w.z0 < w.z1)) fail(child(c, "z1"), "must exceed z0");
  } else if (w.type == "cone") {
    w.axis_point = vec3(c, "axis_point", w.axis_point);
    w.axis = direction(c, "axis", w.axis);
    for (const char* k : {"z_bottom", "r_bottom", "z_top", "r_top"}) required(k);
    w.z_bottom = real(c, "z_bottom", 0);
    w.z_top = real(c, "z_top", 0);
    w.r_bottom = real(c, "r_bottom", 0, non_negative);
    w.r_top = real(c, "r_top", 0, non_negative);
    if (!(w.z_bottom < w.z_top)) fail(child(c, "z_top"), "must exceed z_bottom");
    if (w.r_bottom == 0 && w.r_top == 0) fail(child(c, "r_top"), "r_bottom and r_top cannot both be 0");
    w.inside = flag(c, "inside", true);
  } else {
    required("file");
    fs::path p = text(c, "file", "");
    if (p.is_relative()) p = fs::path(c.src->dir) / p;
    w.file = p.string();
    w.scale = real(c, "scale", 1, positive);
    w.translation = vec3(c, "translation", w.translation);
    w.cell_size = real(c, "cell_size", 0, non_negative);
  }
  if (has(c, "motion")) {
    const Ctx m = child(c, "motion");
    std::vector<std::string> mk = {"velocity", "angular_velocity", "origin"};
    if (w.type == "cylinder") mk.push_back("radial_velocity");
    keys(m, mk);
    w.velocity = vec3(m, "velocity", w.velocity);
    w.angular_velocity = vec3(m, "angular_velocity", w.angular_velocity);
    w.has_origin = has(m, "origin");
    w.origin = vec3(m, "origin", w.origin);
    w.radial_velocity = real(m, "radial_velocity", 0);
  }
  return w;
}

Region parse_region(const Ctx& c) {
  static const std::vector<std::string> shapes = {"box", "cylinder", "frustum", "funnel"};
  if (!c.node.IsMap()) fail(c, "expected a mapping with a 'shape', got " + show(c.node));
  if (!has(c, "shape")) fail(c, "needs a 'shape' (" + list_words(shapes) + ")");
  const std::string shape = choice(c, "shape", "", shapes);
  const std::map<std::string, std::vector<std::string>> specific = {
      {"box", {"min", "max"}},
      {"cylinder", {"base", "radius", "height"}},
      {"frustum", {"base", "r_bottom", "r_top", "height"}},
      {"funnel", {"base", "r_bottom", "r_top", "cone_height", "cylinder_height"}}};
  std::vector<std::string> allowed = {"shape"};
  for (const auto& k : specific.at(shape)) allowed.push_back(k);
  keys(c, allowed);
  for (const auto& k : specific.at(shape))
    if (!has(c, k.c_str())) fail(c, "a " + shape + " region needs '" + k + "'");
  try {
    if (shape == "box") {
      const Vec3 lo = vec3(c, "min", Vec3::Zero()), hi = vec3(c, "max", Vec3::Zero());
      if (!((hi - lo).minCoeff() > 0)) fail(child(c, "max"), "must exceed min on every axis");
      return Region::box(lo, hi);
    }
    const Vec3 base = vec3(c, "base", Vec3::Zero());
    if (shape == "cylinder")
      return Region::cylinder(base, real(c, "radius", 0, positive), real(c, "height", 0, positive));
    if (shape == "frustum")
      return Region::frustum(base, real(c, "r_bottom", 0, non_negative), real(c, "r_top", 0, non_negative),
                             real(c, "height", 0, positive));
    return Region::funnel(base, real(c, "r_bottom", 0, non_negative), real(c, "r_top", 0, positive),
                          real(c, "cone_height", 0, non_negative), real(c, "cylinder_height", 0, non_negative));
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find(c.src->file) == 0) throw;  // one of ours, already located
    rethrow_at(c, e);
  }
}

SizeDistribution parse_size(const Ctx& c) {
  // Keys of any distribution, so a typo gets a suggestion; which of them a type takes is
  // SizeDistribution::from_yaml's to say.
  static const std::vector<std::string> any = {
      "type", "units", "diameter", "min", "max", "basis", "mean", "std", "median", "sigma",
      "geometric_std", "diameters", "fractions", "passing", "passing_percent", "interpolation"};
  if (!c.node.IsMap()) fail(c, "expected a mapping with a 'type', got " + show(c.node));
  keys(c, any);
  try {
    return SizeDistribution::from_yaml(c.node, c.path);
  } catch (const std::invalid_argument& e) {
    rethrow_at(c, e);
  } catch (const YAML::Exception&) {
    fail(c, "a value has the wrong type");
  }
}

ParticleBlockConfig parse_block(const Ctx& c, std::size_t index, std::uint64_t seed,
                                const std::vector<std::string>& materials) {
  keys(c, {"material", "count", "volume_fraction", "region", "size", "velocity", "seed", "method", "gap",
           "attempts", "lattice_spacing", "bottom_up", "allow_shortfall"});
  ParticleBlockConfig b;
  b.where = where(c);
  b.material = text(c, "material", materials.front());
  if (std::find(materials.begin(), materials.end(), b.material) == materials.end()) {
    const std::string near = nearest_choice(b.material, materials);
    fail(child(c, "material"), "no material named '" + b.material + "' (materials: " + list_words(materials) + ")" +
                                   (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  if (!has(c, "region")) fail(c, "needs a 'region' to fill");
  b.region = parse_region(child(c, "region"));
  if (!has(c, "size")) fail(c, "needs a 'size' distribution");
  b.size = parse_size(child(c, "size"));
  if (has(c, "count") == has(c, "volume_fraction")) fail(c, "give one of 'count' and 'volume_fraction'");
  InsertionOptions& o = b.insertion;
  o.count = std::size_t(integer(c, "count", 0, 1, std::int64_t(1) << 31));
  o.volume_fraction = real(c, "volume_fraction", 0, [](double v) -> const char* {
    return v > 0 && v <= 0.74 ? nullptr : "must lie in (0, 0.74]";
  });
  // Each block draws its own stream, so adding a block does not change the ones before it.
  o.seed = std::uint64_t(integer(c, "seed", (long long)((seed + index) & 0x7fffffffffffffffull), 0,
                                 std::numeric_limits<long long>::max()));
  const std::string method = choice(c, "method", "auto", {"auto", "random", "lattice"});
  o.method = method == "random" ? InsertionOptions::Method::Random
             : method == "lattice" ? InsertionOptions::Method::Lattice
                                   : InsertionOptions::Method::Auto;
  o.gap = real(c, "gap", o.gap, non_negative);
  o.attempts = int(integer(c, "attempts", o.attempts, 1, 1000000000));
  o.lattice_spacing = real(c, "lattice_spacing", o.lattice_spacing, [](double v) -> const char* {
    return v >= 1 ? nullptr : "must be >= 1";
  });
  o.bottom_up = flag(c, "bottom_up", o.bottom_up);
  b.velocity = vec3(c, "velocity", b.velocity);
  b.allow_shortfall = flag(c, "allow_shortfall", false);
  return b;
}

OutputConfig parse_output(const Ctx& c) {
  keys(c, {"folder", "every_steps", "every_time", "format", "walls", "wall_resolution"});
  OutputConfig o;
  o.folder = text(c, "folder", o.folder);
  o.every_steps = std::uint64_t(integer(c, "every_steps", 0, 0, std::numeric_limits<long long>::max()));
  o.every_time = real(c, "every_time", 0, non_negative);
  if (o.every_steps > 0 && o.every_time > 0) fail(c, "give every_steps or every_time, not both");
  o.format = choice(c, "format", "vtp", {"vtp", "legacy"}) == "vtp" ? VtkFormat::Xml : VtkFormat::Legacy;
  o.walls = flag(c, "walls", true);
  o.wall_resolution = real(c, "wall_resolution", 0, non_negative);
  return o;
}

RunConfig parse_run(const Ctx& c) {
  keys(c, {"time", "steps", "progress_interval"});
  RunConfig r;
  r.time = real(c, "time", 0, non_negative);
  r.steps = std::uint64_t(integer(c, "steps", 0, 0, std::numeric_limits<long long>::max()));
  if (r.time > 0 && r.steps > 0) fail(c, "give time or steps, not both");
  r.progress_interval = real(c, "progress_interval", r.progress_interval, positive);
  return r;
}

WorldConfig parse_root(const Ctx& root) {
  if (!root.node.IsMap() && !root.node.IsNull()) fail(root, "the file must hold a mapping, not " + show(root.node));
  keys(root, {"gravity", "time_step", "time_step_safety", "skin", "threads", "max_step_travel", "seed",
              "materials", "interactions", "contact", "walls", "particles", "output", "run"});
  WorldConfig cfg;
  cfg.source = root.src->file;
  WorldSettings& s = cfg.settings;
  if (has(root, "gravity")) {
    const Ctx g = child(root, "gravity");
    if (g.node.IsScalar()) {
      const std::string p = choice(root, "gravity", "", {"earth", "moon", "mars", "zero"});
      const double mag = p == "earth" ? 9.81 : p == "moon" ? 1.62 : p == "mars" ? 3.71 : 0.0;
      s.gravity = Vec3(0, 0, -mag);
    } else {
      if (!g.node.IsSequence()) fail(g, "expected [gx, gy, gz] or one of earth, moon, mars, zero");
      s.gravity = vec3_of(g);
    }
  }
  s.time_step = real(root, "time_step", s.time_step, non_negative);
  s.time_step_safety = real(root, "time_step_safety", s.time_step_safety, [](double v) -> const char* {
    return v > 0 && v <= 0.5 ? nullptr : "must lie in (0, 0.5]";
  });
  s.skin = real(root, "skin", s.skin, non_negative);
  s.max_step_travel = real(root, "max_step_travel", s.max_step_travel, positive);
  s.threads = int(integer(root, "threads", 1, 0, 4096));
  if (s.threads == 0) s.threads = omp_get_max_threads();
  cfg.seed = std::uint64_t(integer(root, "seed", 1, 0, std::numeric_limits<long long>::max()));

  // interactions.default first: material self-interactions and pairs start from it.
  Ctx inter{YAML::Node(), "interactions", root.src};
  if (has(root, "interactions")) {
    inter = child(root, "interactions");
    keys(inter, {"default", "pairs"});
    if (has(inter, "default")) {
      const Ctx d = mapping(child(inter, "default"));
      keys(d, kInteractionKeys);
      cfg.default_interaction = parse_interaction(d, Interaction{});
    }
  }

  std::vector<std::string> names;
  if (has(root, "materials")) {
    const auto list = items(child(root, "materials"));
    if (list.empty()) fail(child(root, "materials"), "needs at least one material");
    for (std::size_t i = 0; i < list.size(); ++i) {
      MaterialConfig m = parse_material(list[i], i, cfg.default_interaction);
      if (std::find(names.begin(), names.end(), m.material.name) != names.end())
        fail(has(list[i], "name") ? child(list[i], "name") : list[i], "material name '" + m.material.name + "' used twice");
      names.push_back(m.material.name);
      cfg.materials.push_back(m);
    }
  } else {
    MaterialConfig m;
    m.where = cfg.source;
    cfg.materials.push_back(m);
    names.push_back(m.material.name);
  }

  if (has(inter, "pairs")) {
    for (const Ctx& pc0 : items(child(inter, "pairs"))) {
      const Ctx pc = mapping(pc0);
      std::vector<std::string> allowed = kInteractionKeys;
      allowed.insert(allowed.begin(), "materials");
      keys(pc, allowed);
      if (!has(pc, "materials")) fail(pc, "needs 'materials: [a, b]'");
      const Ctx mc = child(pc, "materials");
      if (!mc.node.IsSequence() || mc.node.size() != 2) fail(mc, "expected two material names [a, b], got " + show(mc.node));
      PairConfig p;
      p.where = where(pc);
      for (std::size_t k = 0; k < 2; ++k) {
        const Ctx n{mc.node[k], at_index(mc.path, k), mc.src};
        if (!n.node.IsScalar()) fail(n, "expected a material name, got " + show(n.node));
        const std::string name = n.node.Scalar();
        if (std::find(names.begin(), names.end(), name) == names.end()) {
          const std::string near = nearest_choice(name, names);
          fail(n, "no material named '" + name + "' (materials: " + list_words(names) + ")" +
                      (near.empty() ? "" : "; did you mean '" + near + "'?"));
        }
        (k == 0 ? p.a : p.b) = name;
      }
      p.interaction = parse_interaction(pc, cfg.default_interaction);
      cfg.interactions.push_back(p);
    }
  }

  if (has(root, "contact")) cfg.contact = parse_contact(child(root, "contact"));
  if (has(root, "walls")) {
    const auto list = items(child(root, "walls"));
    for (std::size_t i = 0; i < list.size(); ++i) cfg.walls.push_back(parse_wall(list[i], i, names));
  }
  if (has(root, "particles")) {
    const auto list = items(child(root, "particles"));
    for (std::size_t i = 0; i < list.size(); ++i) cfg.particles.push_back(parse_block(list[i], i, cfg.seed, names));
  }
  cfg.output = parse_output(has(root, "output") ? child(root, "output") : Ctx{YAML::Node(), "output", root.src});
  cfg.run = parse_run(has(root, "run") ? child(root, "run") : Ctx{YAML::Node(), "run", root.src});
  return cfg;
}

WorldConfig parse_node(const YAML::Node& root, const std::string& name, const std::string& dir) {
  auto src = std::make_shared<Source>(Source{name, dir});
  try {
    return parse_root({root, "", src});
  } catch (const YAML::Exception& e) {  // anything the walk above did not foresee, still located
    throw std::invalid_argument(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::unique_ptr<Wall> make_wall(const WallConfig& c) {
  std::unique_ptr<Wall> w;
  if (c.type == "plane") {
    w = std::make_unique<PlaneWall>(c.point, c.normal, c.extent);
  } else if (c.type == "cylinder") {
    auto cyl = std::make_unique<CylinderWall>(c.axis_point, c.axis, c.radius, c.inside, c.z0, c.z1);
    cyl->set_radial_velocity(c.radial_velocity);
    w = std::move(cyl);
  } else if (c.type == "cone") {
    w = std::make_unique<ConeWall>(c.axis_point, c.axis, c.z_bottom, c.r_bottom, c.z_top, c.r_top, c.inside);
  } else if (c.type == "mesh") {
    SurfaceMesh m;
    try {
      m = load_mesh(c.file, c.scale);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string("file: ") + e.what());
    }
    for (Vec3& v : m.vertices) v += c.translation;
    w = std::make_unique<MeshWall>(std::move(m), c.cell_size);
  } else {
    throw std::invalid_argument("type: unknown wall type '" + c.type + "'");
  }
  w->name = c.name;
  w->velocity = c.velocity;
  w->angular_velocity = c.angular_velocity;
  if (c.has_origin) w->origin = c.origin;
  w->enabled = c.enabled;
  return w;
}

}  // namespace

WorldConfig parse_world_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "config");
  return parse_node(root, path, fs::path(path).parent_path().string());
}

WorldConfig parse_world_config_string(const std::string& yaml, const std::string& name, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw std::invalid_argument(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  return parse_node(root, name, base_dir);
}

void build_world(const WorldConfig& c, World& w) {
  if (w.materials().size() || w.particles().size() || !w.walls().empty())
    throw std::invalid_argument(c.source + ": build_world needs an empty world");
  w.settings() = c.settings;
  for (const auto& m : c.materials) {
    try {
      w.materials().add(m.material);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(m.where + ": " + e.what());
    }
  }
  w.materials().set_default_interaction(c.default_interaction);
  for (const auto& m : c.materials)
    if (m.has_self_interaction) {
      const int k = w.materials().find(m.material.name);
      w.materials().set_interaction(k, k, m.self_interaction);
    }
  for (const auto& p : c.interactions)
    w.materials().set_interaction(w.materials().find(p.a), w.materials().find(p.b), p.interaction);
  w.set_contact_model(c.contact);
  for (const auto& wc : c.walls) {
    try {
      std::unique_ptr<Wall> wall = make_wall(wc);
      wall->material = w.materials().find(wc.material);
      w.add_wall(std::move(wall));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(wc.where + ": " + e.what());
    }
  }
  for (const auto& b : c.particles) {
    InsertionOptions opt = b.insertion;
    if (w.particles().size()) opt.avoid = &w.particles();
    InsertionResult r;
    try {
      r = fill_region(b.region, b.size, opt);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(b.where + ": " + e.what());
    }
    if (!r.complete() && !b.allow_shortfall)
      throw std::invalid_argument(b.where + ": placed " + std::to_string(r.placed()) + " of " +
                                  std::to_string(r.requested) + " particles (" + r.shortfall +
                                  "); enlarge the region, ask for fewer, or set allow_shortfall: true");
    add_to_world(w, r, w.materials().find(b.material), b.velocity);
  }
}

WorldConfig load_world(const std::string& path, World& world) {
  WorldConfig c = parse_world_config(path);
  build_world(c, world);
  return c;
}

}  // namespace regolith
