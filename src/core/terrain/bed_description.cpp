#include "terrain/bed_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/yaml_section.hpp"
#include "terrain/calibrated_material.hpp"
#include "world/size_distribution.hpp"

namespace regolith {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}
void positive(double v, const std::string& field, const char* unit) {
  if (!(std::isfinite(v) && v > 0)) bad(field, std::string("must be a positive finite number (") + unit + ")");
}
void non_negative(double v, const std::string& field, const char* unit) {
  if (!(std::isfinite(v) && v >= 0)) bad(field, std::string("must be a finite number >= 0 (") + unit + ")");
}

void boolean(YamlSection& s, const std::string& key, bool& v) {
  const YAML::Node n = s.raw(key);
  if (!n || n.IsNull()) return;
  if (!n.IsScalar()) s.fail(s.field(key), "expected true or false");
  const std::string t = n.Scalar();
  if (t == "true" || t == "True" || t == "yes") v = true;
  else if (t == "false" || t == "False" || t == "no") v = false;
  else s.fail(s.field(key), "expected true or false, got '" + t + "'");
}

Vec3 gravity_preset(const std::string& p) {
  const double g = p == "earth" ? 9.81 : p == "moon" ? 1.62 : p == "mars" ? 3.71 : 0.0;
  return Vec3(0, 0, -g);
}

}  // namespace

void BedDescription::validate() const {
  if (material_file.empty()) bad("material", "missing: the calibrated material file of the bed");
  positive(length, "bin.length", "m");
  positive(width, "bin.width", "m");
  positive(depth, "bin.depth", "m");
  if (!(std::isfinite(scale_tolerance) && scale_tolerance >= 1))
    bad("particles.scale_tolerance", "must be a finite number >= 1 (a ratio of diameters)");
  if (!gravity.allFinite()) bad("gravity", "must be finite");
  if (!(gravity.z() < 0)) bad("gravity", "must point down (a negative z component): grains are rained onto the floor");
  if (threads < 1 || threads > 256) bad("threads", "must lie in [1, 256]");
  if (!(time_step_safety > 0 && time_step_safety <= 0.5)) bad("time_step_safety", "must lie in (0, 0.5]");
  non_negative(pluviation.drop_height, "pluviation.drop_height", "m");
  positive(pluviation.deposition_rate, "pluviation.deposition_rate", "kg/(m^2 s)");
  non_negative(pluviation.layer_thickness, "pluviation.layer_thickness", "m");
  if (!(pluviation.layer_volume_fraction > 0 && pluviation.layer_volume_fraction <= 0.35))
    bad("pluviation.layer_volume_fraction", "must lie in (0, 0.35] (random insertion jams above)");
  if (!(std::isfinite(pluviation.overfill) && pluviation.overfill >= 1 && pluviation.overfill <= 3))
    bad("pluviation.overfill", "must lie in [1, 3]");
  positive(settling.kinetic_energy_per_grain, "settling.kinetic_energy_per_grain", "J");
  non_negative(settling.min_time, "settling.min_time", "s");
  positive(settling.max_time, "settling.max_time", "s");
  if (settling.max_time < settling.min_time) bad("settling.max_time", "must be >= settling.min_time");
  if (compaction.enabled) {
    non_negative(compaction.target_bulk_density, "compaction.target_bulk_density", "kg/m^3");
    non_negative(compaction.target_pressure, "compaction.target_pressure", "Pa");
    if (compaction.target_bulk_density == 0 && compaction.target_pressure == 0)
      bad("compaction.target_bulk_density", "compaction needs a target_bulk_density or a target_pressure > 0");
    positive(compaction.speed, "compaction.speed", "m/s");
    positive(compaction.max_time, "compaction.max_time", "s");
  }
  non_negative(recycling.window_length, "recycling.window_length", "m");
  if (recycling.window_length != 0 && std::fabs(recycling.window_length - length) > 1e-12 * length)
    bad("recycling.window_length", "the window is the bin: 0 or bin.length");
  non_negative(recycling.slab, "recycling.slab", "m");
  non_negative(recycling.behind, "recycling.behind", "m");
  non_negative(height_map_resolution, "height_map_resolution", "m");
}

SizeDistribution BedDescription::size_distribution(const std::string& fallback_yaml, double fallback_d50) const {
  if (!size_distribution_yaml.empty())
    return SizeDistribution::from_yaml_text(size_distribution_yaml, "particles.size_distribution");
  if (!fallback_yaml.empty())
    return SizeDistribution::from_yaml_text(fallback_yaml, "material particles.size_distribution");
  if (fallback_d50 > 0) return SizeDistribution::monodisperse(fallback_d50);
  bad("particles.size_distribution", "missing, and the material file gives neither a size distribution nor a d50");
}

std::string BedDescription::to_yaml() const {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "material" << YAML::Value << material_file;
  e << YAML::Key << "force" << YAML::Value << force;
  e << YAML::Key << "bin" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "length" << YAML::Value << number_text(length);
  e << YAML::Key << "width" << YAML::Value << number_text(width);
  e << YAML::Key << "depth" << YAML::Value << number_text(depth);
  e << YAML::EndMap;
  e << YAML::Key << "particles" << YAML::Value << YAML::BeginMap;
  if (!size_distribution_yaml.empty())
    e << YAML::Key << "size_distribution" << YAML::Value << YAML::Load(size_distribution_yaml);
  e << YAML::Key << "scale_tolerance" << YAML::Value << number_text(scale_tolerance);
  if (!shape.empty()) e << YAML::Key << "shape" << YAML::Value << shape;
  e << YAML::EndMap;
  if (gravity_text == "earth" || gravity_text == "moon" || gravity_text == "mars")
    e << YAML::Key << "gravity" << YAML::Value << gravity_text;
  else
    e << YAML::Key << "gravity" << YAML::Value << YAML::Flow << YAML::BeginSeq << number_text(gravity.x())
      << number_text(gravity.y()) << number_text(gravity.z()) << YAML::EndSeq;
  e << YAML::Key << "seed" << YAML::Value << seed;
  e << YAML::Key << "threads" << YAML::Value << threads;
  e << YAML::Key << "time_step_safety" << YAML::Value << number_text(time_step_safety);
  e << YAML::Key << "pluviation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "drop_height" << YAML::Value << number_text(pluviation.drop_height);
  e << YAML::Key << "deposition_rate" << YAML::Value << number_text(pluviation.deposition_rate);
  e << YAML::Key << "layer_thickness" << YAML::Value << number_text(pluviation.layer_thickness);
  e << YAML::Key << "layer_volume_fraction" << YAML::Value << number_text(pluviation.layer_volume_fraction);
  e << YAML::Key << "overfill" << YAML::Value << number_text(pluviation.overfill);
  e << YAML::EndMap;
  e << YAML::Key << "settling" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "kinetic_energy_per_grain" << YAML::Value << number_text(settling.kinetic_energy_per_grain);
  e << YAML::Key << "min_time" << YAML::Value << number_text(settling.min_time);
  e << YAML::Key << "max_time" << YAML::Value << number_text(settling.max_time);
  e << YAML::EndMap;
  e << YAML::Key << "compaction" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << compaction.enabled;
  e << YAML::Key << "target_bulk_density" << YAML::Value << number_text(compaction.target_bulk_density);
  e << YAML::Key << "target_pressure" << YAML::Value << number_text(compaction.target_pressure);
  e << YAML::Key << "speed" << YAML::Value << number_text(compaction.speed);
  e << YAML::Key << "max_time" << YAML::Value << number_text(compaction.max_time);
  e << YAML::EndMap;
  e << YAML::Key << "levelling" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << levelling.enabled;
  e << YAML::EndMap;
  e << YAML::Key << "recycling" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << recycling.enabled;
  e << YAML::Key << "window_length" << YAML::Value << number_text(recycling.window_length);
  e << YAML::Key << "slab" << YAML::Value << number_text(recycling.slab);
  e << YAML::Key << "behind" << YAML::Value << number_text(recycling.behind);
  e << YAML::EndMap;
  e << YAML::Key << "height_map_resolution" << YAML::Value << number_text(height_map_resolution);
  e << YAML::EndMap;
  if (!e.good()) throw std::runtime_error("bed description: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

namespace {

BedDescription parse_root(const YAML::Node& root, const std::string& name, const std::string& base_dir) {
  BedDescription d;
  d.source = name;
  if (!root.IsMap()) throw std::invalid_argument(name + ": (top level): must be a map (a bed description)");
  YamlSection top(root, "", name);
  std::string material;
  top.str("material", material);
  if (material.empty()) top.fail("material", "missing: the path of the calibrated material file (config/materials/)");
  d.material_file = fs::path(material).is_absolute() ? material : (fs::path(base_dir) / material).lexically_normal().string();
  boolean(top, "force", d.force);
  {
    YamlSection b = top.sub("bin");
    if (!root["bin"]) top.fail("bin", "missing: the bin's length, width and depth (m)");
    d.length = d.width = d.depth = std::nan("");
    b.num("length", d.length);
    b.num("width", d.width);
    b.num("depth", d.depth);
    for (const char* k : {"length", "width", "depth"})
      if (!root["bin"][k]) b.fail(b.field(k), "missing (m)");
    b.finish();
  }
  {
    YamlSection p = top.sub("particles");
    if (const YAML::Node sd = p.raw("size_distribution"); sd && !sd.IsNull()) {
      d.size_distribution_yaml = YAML::Dump(sd);
      try {
        SizeDistribution::from_yaml(sd, "particles.size_distribution");
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(name + ": " + e.what());
      }
    }
    p.num("scale_tolerance", d.scale_tolerance);
    p.str("shape", d.shape);
    if (!d.shape.empty() && d.shape != "sphere" && !fs::path(d.shape).is_absolute())
      d.shape = (fs::path(base_dir) / d.shape).lexically_normal().string();
    p.finish();
  }
  if (const YAML::Node g = top.raw("gravity"); g && !g.IsNull()) {
    if (g.IsScalar()) {
      const std::string t = g.Scalar();
      if (t != "earth" && t != "moon" && t != "mars")
        top.fail("gravity", "expected earth | moon | mars or [gx, gy, gz] (m/s^2), got '" + t + "'");
      d.gravity_text = t;
      d.gravity = gravity_preset(t);
    } else if (g.IsSequence() && g.size() == 3) {
      for (int k = 0; k < 3; ++k) {
        YAML::Node wrap;
        wrap["v"] = g[k];
        double v = 0;
        YamlSection ws(wrap, "gravity[" + std::to_string(k) + "]", name);
        ws.num("v", v);
        d.gravity[k] = v;
      }
      d.gravity_text = "vector";
    } else {
      top.fail("gravity", "expected earth | moon | mars or [gx, gy, gz] (m/s^2)");
    }
  }
  long long seed = 1;
  top.integer("seed", seed);
  if (seed < 0) top.fail("seed", "must be >= 0");
  d.seed = std::uint64_t(seed);
  top.integer("threads", d.threads);
  top.num("time_step_safety", d.time_step_safety);
  {
    YamlSection s = top.sub("pluviation");
    s.num("drop_height", d.pluviation.drop_height);
    s.num("deposition_rate", d.pluviation.deposition_rate);
    s.num("layer_thickness", d.pluviation.layer_thickness);
    s.num("layer_volume_fraction", d.pluviation.layer_volume_fraction);
    s.num("overfill", d.pluviation.overfill);
    s.finish();
  }
  {
    YamlSection s = top.sub("settling");
    s.num("kinetic_energy_per_grain", d.settling.kinetic_energy_per_grain);
    s.num("min_time", d.settling.min_time);
    s.num("max_time", d.settling.max_time);
    s.finish();
  }
  {
    YamlSection s = top.sub("compaction");
    boolean(s, "enabled", d.compaction.enabled);
    s.num("target_bulk_density", d.compaction.target_bulk_density);
    s.num("target_pressure", d.compaction.target_pressure);
    s.num("speed", d.compaction.speed);
    s.num("max_time", d.compaction.max_time);
    s.finish();
  }
  {
    YamlSection s = top.sub("levelling");
    boolean(s, "enabled", d.levelling.enabled);
    s.finish();
  }
  {
    YamlSection s = top.sub("recycling");
    boolean(s, "enabled", d.recycling.enabled);
    s.num("window_length", d.recycling.window_length);
    s.num("slab", d.recycling.slab);
    s.num("behind", d.recycling.behind);
    s.finish();
  }
  top.num("height_map_resolution", d.height_map_resolution);
  top.finish();
  try {
    d.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
  return d;
}

}  // namespace

BedDescription parse_bed_description(const std::string& yaml, const std::string& name, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  try {
    return parse_root(root, name, base_dir);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(with_yaml_line(root, name, e.what()));
  }
}

BedDescription read_bed_description(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument(path + ": bed description cannot be opened (missing or unreadable)");
  std::ostringstream s;
  s << f.rdbuf();
  const fs::path dir = fs::path(path).parent_path();
  return parse_bed_description(s.str(), path, dir.empty() ? "." : dir.string());
}

}  // namespace regolith
