// A soil bin's save, load and reset (terrain/bed.hpp).
//
// A bed file is YAML: the description, the material's provenance (its path, relative to the
// package root when it lies inside the package, and its FNV-1a 64 hash), the stats of the
// preparation and the name and hash of the engine checkpoint (io/checkpoint) written beside it,
// whose extras carry the description and the initial height map again.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/wall.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/yaml_section.hpp"
#include "terrain/bed_impl.hpp"

namespace regolith {
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "regolith-bed 1";

std::string read_all(const std::string& path, const std::string& what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(what + " '" + path + "': cannot be opened (missing or unreadable)");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string temp_name() {
  static std::atomic<unsigned> counter{0};
  return (fs::temp_directory_path() /
          ("regolith_bed_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".ckpt"))
      .string();
}

// The regolith package root above `start` (a folder with package.xml naming regolith), or "".
fs::path package_root_above(fs::path start) {
  std::error_code ec;
  start = fs::absolute(start, ec).lexically_normal();
  for (fs::path p = start; !p.empty(); p = p.parent_path()) {
    const fs::path px = p / "package.xml";
    if (fs::is_regular_file(px, ec)) {
      std::ifstream f(px);
      std::ostringstream s;
      s << f.rdbuf();
      if (s.str().find("<name>regolith</name>") != std::string::npos) return p;
    }
    if (p == p.parent_path()) break;
  }
  return {};
}

std::string encode_map(const HeightMap& m) {
  std::string s;
  auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  put(&m.resolution, sizeof m.resolution);
  put(&m.x0, sizeof m.x0);
  put(&m.y0, sizeof m.y0);
  put(&m.nx, sizeof m.nx);
  put(&m.ny, sizeof m.ny);
  put(m.z.data(), m.z.size() * sizeof(float));
  return s;
}

HeightMap decode_map(const std::string& s, const std::string& where) {
  HeightMap m;
  const std::size_t head = 3 * sizeof(double) + 2 * sizeof(int);
  if (s.size() < head) throw std::invalid_argument(where + ": initial height map truncated");
  const char* p = s.data();
  std::memcpy(&m.resolution, p, sizeof(double));
  std::memcpy(&m.x0, p + 8, sizeof(double));
  std::memcpy(&m.y0, p + 16, sizeof(double));
  std::memcpy(&m.nx, p + 24, sizeof(int));
  std::memcpy(&m.ny, p + 28, sizeof(int));
  const std::size_t n = std::size_t(std::max(m.nx, 0)) * std::size_t(std::max(m.ny, 0));
  if (s.size() != head + n * sizeof(float)) throw std::invalid_argument(where + ": initial height map has the wrong size");
  m.z.resize(n);
  std::memcpy(m.z.data(), p + head, n * sizeof(float));
  return m;
}

std::string checkpoint_path_for(const std::string& bed_file) {
  fs::path p(bed_file);
  if (p.extension() == ".yaml" || p.extension() == ".yml") return p.replace_extension(".ckpt").string();
  return bed_file + ".ckpt";
}

std::string description_yaml(const Bed::Impl& b) {
  BedDescription d = b.desc;
  d.material_file = b.material_ref;
  // An explicit clump shape inside the package is named as the material is, package-relative
  // (load() resolves it under the package root the material is found in), not by this
  // machine's path.
  if (!d.shape.empty() && d.shape != "sphere") {
    std::string kind, ref;
    bed_detail::reference_of(d.shape, kind, ref);
    if (kind == "package" && b.material_kind == "package") d.shape = ref;
  }
  return d.to_yaml();
}

}  // namespace

namespace bed_detail {

std::string checkpoint_bytes(const World& w) {
  const std::string tmp = temp_name();
  save_checkpoint(w, tmp);
  std::string bytes = read_all(tmp, "checkpoint");
  std::error_code ec;
  fs::remove(tmp, ec);
  return bytes;
}

void restore_from_bytes(World& w, const std::string& bytes) {
  const std::string tmp = temp_name();
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    if (!f) throw std::runtime_error("bed reset: cannot write the temporary checkpoint '" + tmp + "'");
  }
  try {
    restore_checkpoint(w, tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::remove(tmp, ec);
}

void reference_of(const std::string& path, std::string& kind, std::string& ref) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec).lexically_normal();
  const fs::path root = package_root_above(abs.parent_path());
  if (!root.empty()) {
    const fs::path rel = abs.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != "..") {
      kind = "package";
      ref = rel.generic_string();
      return;
    }
  }
  kind = "absolute";
  ref = abs.string();
}

}  // namespace bed_detail

void Bed::save(const std::string& path) const {
  const Impl& b = *impl_;
  const World& w = *b.world;
  if (w.walls().size() != b.bed_walls) {
    std::string names;
    for (std::size_t k = b.bed_walls; k < w.walls().size(); ++k)
      names += (names.empty() ? "'" : ", '") + w.walls()[k]->name + "'";
    throw std::logic_error("bed save '" + path + "': the world holds walls that are not the bed's (" + names +
                           "); a loaded bed could not rebuild them: remove them (or reset()) before saving");
  }
  const std::string ckpt = checkpoint_path_for(path);
  std::error_code ec;
  if (const fs::path dir = fs::path(path).parent_path(); !dir.empty()) fs::create_directories(dir, ec);
  CheckpointExtras extras;
  extras["bed.format"] = kFormat;
  extras["bed.description"] = description_yaml(b);
  extras["bed.material_hash"] = hash_text(b.material.hash);
  extras["bed.initial_height_map"] = encode_map(b.initial_map);
  save_checkpoint(w, ckpt, extras);
  const std::uint64_t ckpt_hash = file_hash(ckpt);

  const BedStats s = bed_detail::measure(b);
  YAML::Emitter e;
  e << YAML::Comment("A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.");
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << kFormat;
  e << YAML::Key << "material" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << b.material_ref;
  e << YAML::Key << "relative_to" << YAML::Value << b.material_kind;
  e << YAML::Key << "hash" << YAML::Value << hash_text(b.material.hash);
  e << YAML::Key << "hash_kind" << YAML::Value << "fnv1a64 of the file's bytes";
  e << YAML::EndMap;
  e << YAML::Key << "checkpoint" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << fs::path(ckpt).filename().string();
  e << YAML::Key << "hash" << YAML::Value << hash_text(ckpt_hash);
  e << YAML::Key << "threads" << YAML::Value << w.settings().threads;
  e << YAML::Key << "time" << YAML::Value << number_text(w.time());
  e << YAML::Key << "steps" << YAML::Value << w.steps();
  e << YAML::EndMap;
  e << YAML::Key << "description" << YAML::Value << YAML::Load(description_yaml(b));
  e << YAML::Key << "stats" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "particles" << YAML::Value << s.particles;
  e << YAML::Key << "grains" << YAML::Value << s.grains;
  e << YAML::Key << "inserted" << YAML::Value << s.inserted;
  e << YAML::Key << "porosity" << YAML::Value << number_text(s.porosity);
  e << YAML::Key << "core_porosity" << YAML::Value << number_text(s.core_porosity);
  e << YAML::Key << "bulk_density" << YAML::Value << number_text(s.bulk_density);
  e << YAML::Key << "surface_mean" << YAML::Value << number_text(s.surface_mean);
  e << YAML::Key << "surface_std" << YAML::Value << number_text(s.surface_std);
  e << YAML::Key << "surface_min" << YAML::Value << number_text(s.surface_min);
  e << YAML::Key << "surface_max" << YAML::Value << number_text(s.surface_max);
  e << YAML::Key << "grain_volume" << YAML::Value << number_text(s.grain_volume);
  e << YAML::Key << "time_step" << YAML::Value << number_text(s.time_step);
  e << YAML::Key << "preparation_seconds" << YAML::Value << number_text(s.preparation_seconds);
  e << YAML::Key << "simulated_seconds" << YAML::Value << number_text(s.simulated_seconds);
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& wn : s.warnings) e << wn;
  e << YAML::EndSeq;
  e << YAML::EndMap;
  e << YAML::EndMap;
  if (!e.good()) throw std::runtime_error("bed save '" + path + "': " + e.GetLastError());
  write_file_atomically(path, e.c_str(), "bed save");
}

std::unique_ptr<Bed> Bed::load(const std::string& path) {
  const std::string text = read_all(path, "bed file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  std::unique_ptr<Bed> bed(new Bed());
  Impl& b = *bed->impl_;
  const fs::path dir = fs::path(path).parent_path();
  std::string ckpt_file, ckpt_hash, mat_hash;
  std::size_t saved_particles = 0;
  try {
    if (!root.IsMap()) throw std::invalid_argument(path + ": (top level): must be a map (a bed file)");
    YamlSection top(root, "", path);
    std::string format;
    top.str("format", format);
    if (format != kFormat) top.fail("format", "expected '" + std::string(kFormat) + "', got '" + format + "': not a bed file");
    {
      YamlSection m = top.sub("material");
      m.str("file", b.material_ref);
      m.str("relative_to", b.material_kind);
      m.str("hash", mat_hash);
      std::string kind_text;
      m.str("hash_kind", kind_text);
      m.finish();
      if (b.material_ref.empty()) m.fail("material.file", "missing");
      if (b.material_kind != "package" && b.material_kind != "absolute")
        m.fail("material.relative_to", "expected package or absolute, got '" + b.material_kind + "'");
    }
    {
      YamlSection c = top.sub("checkpoint");
      c.str("file", ckpt_file);
      c.str("hash", ckpt_hash);
      int threads = 0;
      c.integer("threads", threads);
      double t = 0;
      c.num("time", t);
      std::uint64_t steps = 0;
      c.integer("steps", steps);
      c.finish();
      if (ckpt_file.empty()) c.fail("checkpoint.file", "missing");
    }
    const YAML::Node dn = top.raw("description");
    if (!dn || !dn.IsMap()) top.fail("description", "missing or not a map");
    b.desc = parse_bed_description(YAML::Dump(dn), path + " description", ".");
    if (const YAML::Node st = top.raw("stats"); st && st.IsMap()) {
      YamlSection s(st, "stats", path);
      s.num("preparation_seconds", b.prepared.preparation_seconds);
      s.num("simulated_seconds", b.prepared.simulated_seconds);
      s.integer("inserted", b.prepared.inserted);
      s.integer("particles", saved_particles);
      if (const YAML::Node wn = s.raw("warnings"); wn && wn.IsSequence())
        for (const auto& x : wn) b.prepared.warnings.push_back(x.Scalar());
      // the rest are measurements, recomputed from the grains
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(with_yaml_line(root, path, e.what()));
  }
  // ---- the material: where it is now, and whether it is the one the bed was made of
  std::string resolved;
  if (b.material_kind == "package") {
    // above the working folder, above the bed file, then the package this build was made from
    // (a bed saved in a cluster's shared folder, read from there): the hash below says whether
    // the file found is the bed's own
    std::vector<fs::path> roots{package_root_above(fs::current_path()), package_root_above(dir.empty() ? "." : dir)};
#ifdef REGOLITH_SOURCE_DIR
    roots.push_back(package_root_above(REGOLITH_SOURCE_DIR));
#endif
    std::error_code ec;
    for (const fs::path& r : roots)
      if (!r.empty() && fs::is_regular_file(r / b.material_ref, ec)) {
        resolved = (r / b.material_ref).string();
        // a relative explicit shape is package-relative (description_yaml)
        if (!b.desc.shape.empty() && b.desc.shape != "sphere" && fs::path(b.desc.shape).is_relative())
          b.desc.shape = (r / b.desc.shape).lexically_normal().string();
        break;
      }
    if (resolved.empty())
      throw std::invalid_argument(path + ": material.file: '" + b.material_ref +
                                  "' not found under the regolith package root (searched above the working folder, above the bed file and in the package this build was made from)");
  } else {
    resolved = b.material_ref;
  }
  std::uint64_t now = 0;
  try {
    now = file_hash(resolved);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path + ": material.file: " + e.what());
  }
  if (hash_text(now) != mat_hash)
    throw std::invalid_argument(path + ": material.hash: the material file '" + resolved + "' now hashes to " +
                                hash_text(now) + ", the bed was prepared from " + mat_hash +
                                ": the material changed since; prepare the bed again");
  b.desc.material_file = resolved;
  b.desc.source = path;
  bed_detail::check_against_material(b);
  bed_detail::build_world(b);
  // ---- the checkpoint
  const std::string ckpt = (dir / ckpt_file).string();
  std::string bytes;
  try {
    bytes = read_all(ckpt, "checkpoint");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path + ": checkpoint.file: " + e.what());
  }
  if (hash_text(fnv1a64(bytes)) != ckpt_hash)
    throw std::invalid_argument(path + ": checkpoint.hash: '" + ckpt + "' hashes to " + hash_text(fnv1a64(bytes)) +
                                ", this bed file was saved with " + ckpt_hash + ": not this bed's checkpoint");
  CheckpointExtras extras;
  try {
    restore_checkpoint(*b.world, ckpt, &extras);
  } catch (const CheckpointError& e) {
    throw std::invalid_argument(path + ": checkpoint: does not match the bed description: " + e.what());
  }
  // The checkpoint re-poses walls that moved (the window moves the end walls), so another bin's
  // checkpoint would pass its checks: the bin itself must be the description's.
  {
    const World& w = *b.world;
    auto plane_at = [&](const char* name) -> Vec3 {
      for (std::size_t k = 0; k < b.bed_walls; ++k)
        if (w.walls()[k]->name == name)
          if (const auto* pw = dynamic_cast<const PlaneWall*>(w.walls()[k].get())) return pw->point();
      return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    };
    const double tol = 1e-9 * (1 + b.desc.length + b.desc.width);
    auto check = [&](double have, double want, const std::string& what) {
      if (!(std::fabs(have - want) <= tol))
        throw std::invalid_argument(path + ": checkpoint: does not match the bed description: its " + what + " is " +
                                    number_text(have, 6) + " m, the description's " + number_text(want, 6) + " m");
    };
    check(plane_at("floor").z(), 0.0, "floor (floor z)");
    check(plane_at("wall_y_min").y(), -0.5 * b.desc.width, "wall_y_min y (bin.width)");
    check(plane_at("wall_y_max").y(), 0.5 * b.desc.width, "wall_y_max y (bin.width)");
    check(plane_at("wall_x_max").x() - plane_at("wall_x_min").x(), b.desc.length,
          "distance from wall_x_min to wall_x_max (bin.length)");
    if (saved_particles && w.particles().size() != saved_particles)
      throw std::invalid_argument(path + ": checkpoint: holds " + std::to_string(w.particles().size()) +
                                  " grains, the bed file's stats.particles " + std::to_string(saved_particles));
  }
  if (extras["bed.format"] != kFormat)
    throw std::invalid_argument(path + ": checkpoint: '" + ckpt + "' is not a bed checkpoint (no " + kFormat + " extras)");
  if (extras["bed.material_hash"] != mat_hash)
    throw std::invalid_argument(path + ": checkpoint: '" + ckpt + "' was saved from material " +
                                extras["bed.material_hash"] + ", the bed file names " + mat_hash);
  b.initial_map = decode_map(extras["bed.initial_height_map"], path + ": checkpoint");
  b.reset_checkpoint = std::move(bytes);
  return bed;
}

void Bed::reset() {
  Impl& b = *impl_;
  World& w = *b.world;
  // The bodies' walls (after the bed's own) leave while the bed's state is restored, then return.
  std::vector<std::unique_ptr<Wall>> extra;
  for (std::size_t k = b.bed_walls; k < w.walls().size(); ++k) extra.push_back(std::move(w.walls()[k]));
  w.walls().resize(b.bed_walls);
  try {
    bed_detail::restore_from_bytes(w, b.reset_checkpoint);
  } catch (...) {
    for (auto& x : extra) w.walls().push_back(std::move(x));
    throw;
  }
  for (auto& x : extra) w.walls().push_back(std::move(x));
}

}  // namespace regolith
