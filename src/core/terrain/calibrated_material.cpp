#include "terrain/calibrated_material.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/portable_path.hpp"
#include "io/yaml_section.hpp"

namespace regolith {

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

namespace {
std::string read_bytes(const std::string& path, const std::string& what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(what + " '" + path + "': cannot be opened (missing or unreadable)");
  std::ostringstream s;
  s << f.rdbuf();
  if (f.bad()) throw std::runtime_error(what + " '" + path + "': read error");
  return s.str();
}
}  // namespace

std::uint64_t file_hash(const std::string& path) { return fnv1a64(read_bytes(path, "file")); }

std::string hash_text(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

std::string with_yaml_line(const YAML::Node& root, const std::string& file, const std::string& message) {
  const std::string head = file + ": ";
  if (message.compare(0, head.size(), head) != 0) return message;
  const std::size_t end = message.find(": ", head.size());
  if (end == std::string::npos) return message;
  const std::string path = message.substr(head.size(), end - head.size());
  // Walk the key path as far as it exists; the deepest node found gives the line.
  YAML::Node cur(root);  // shares the tree: the marks are the file's
  int line = cur.IsDefined() ? cur.Mark().line : -1;
  std::size_t a = 0;
  while (a <= path.size()) {
    const std::size_t b = path.find('.', a);
    const std::string key = path.substr(a, b == std::string::npos ? std::string::npos : b - a);
    if (!cur.IsMap()) break;
    const YAML::Node next = static_cast<const YAML::Node&>(cur)[key];  // const: never inserts
    if (!next.IsDefined()) break;
    // the key's own mark is the better pointer for unknown keys; the value's for bad values
    for (const auto& kv : cur)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) line = kv.first.Mark().line;
    cur.reset(next);
    if (b == std::string::npos) break;
    a = b + 1;
  }
  if (line < 0) return message;
  return file + ":" + std::to_string(line + 1) + ": " + message.substr(head.size());
}

namespace {

void read_spec(YamlSection s, ContactModelSpec& c) {
  s.str("normal", c.normal);
  s.str("damping", c.damping);
  s.str("tangential", c.tangential);
  s.str("rolling", c.rolling);
  s.str("adhesion", c.adhesion);
  s.str("bond", c.bond);
  s.finish();
}

CalibratedMaterial parse(const YAML::Node& root, const std::string& path) {
  CalibratedMaterial m;
  m.path = path;
  if (!root.IsMap()) throw std::invalid_argument(path + ": (top level): must be a map (a calibrated material file)");
  YamlSection top(root, "", path);
  const YAML::Node mat = top.raw("material");
  if (!mat || !mat.IsMap())
    top.fail("material", "missing or not a map: not a calibrated material file (written by regolith_aor --calibrate)");
  read_material(YamlSection(mat, "material", path), m.material);
  m.material.validate(path + ": material");
  if (const YAML::Node w = top.raw("wall_material"); w && !w.IsNull()) {
    read_material(YamlSection(w, "wall_material", path), m.wall_material);
    m.wall_material.validate(path + ": wall_material");
    m.has_wall_material = true;
  } else {
    m.wall_material = m.material;
    m.wall_material.name = "wall";
  }
  if (m.wall_material.name == m.material.name) top.fail("wall_material.name", "must differ from material.name");
  {
    YamlSection p = top.sub("particles");
    p.num("d50", m.d50);
    if (const YAML::Node sd = p.raw("size_distribution"); sd && !sd.IsNull()) m.size_distribution_yaml = YAML::Dump(sd);
    p.str("shape", m.shape);
    if (m.shape != "sphere") m.shape = path_from_file_of(m.shape, path);  // a clump file beside this one
    p.finish();
    if (m.d50 < 0 || (m.d50 == 0 && root["particles"] && root["particles"]["d50"]))
      p.fail("particles.d50", "must be > 0 (m)");
  }
  const YAML::Node cn = top.raw("contact");
  if (!cn || !cn.IsMap()) top.fail("contact", "missing or not a map");
  read_spec(YamlSection(cn, "contact", path), m.contact);
  try {
    ContactModel check(m.contact);
  } catch (const std::invalid_argument& e) {
    top.fail("contact", e.what());
  }
  const YAML::Node pp = top.raw("particle_particle");
  if (!pp || !pp.IsMap()) top.fail("particle_particle", "missing or not a map");
  read_interaction(YamlSection(pp, "particle_particle", path), m.particle_particle);
  m.particle_particle.validate(path + ": particle_particle");
  if (const YAML::Node pw = top.raw("particle_wall"); pw && !pw.IsNull()) {
    read_interaction(YamlSection(pw, "particle_wall", path), m.particle_wall);
    m.particle_wall.validate(path + ": particle_wall");
  } else {
    m.particle_wall = m.particle_particle;
  }
  if (const YAML::Node cal = top.raw("calibration"); cal && !cal.IsNull()) {
    if (!cal.IsMap()) top.fail("calibration", "must be a map");
    m.calibration_yaml = YAML::Dump(cal);
    if (const YAML::Node g = cal["gravity_m_s2"]) {
      YamlSection c(cal, "calibration", path);
      c.num("gravity_m_s2", m.calibration_gravity);  // the rest of the block is a free-form record
    }
  }
  top.finish();
  return m;
}

}  // namespace

CalibratedMaterial read_calibrated_material(const std::string& path) {
  const std::string bytes = read_bytes(path, "material file");
  YAML::Node root;
  try {
    root = YAML::Load(bytes);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  CalibratedMaterial m;
  try {
    m = parse(root, path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(with_yaml_line(root, path, e.what()));
  }
  m.hash = fnv1a64(bytes);
  return m;
}

}  // namespace regolith
