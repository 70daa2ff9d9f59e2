// The angle-of-repose protocol: configuration (YAML, named parameters, validation), the result
// file and progress-line formats of the regolith_aor tool, and the process-parallel batch
// runner. The run itself (a World through fill -> settle -> discharge -> rest -> measure) is in
// angle_of_repose_run.cpp.
#include "protocols/angle_of_repose.hpp"

#include "world/clumps.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/portable_path.hpp"
#include "io/progress_line.hpp"
#include "io/yaml_section.hpp"
#include "protocols/config_checks.hpp"
#include "protocols/process_batch.hpp"
#include "protocols/tool_batch.hpp"
#include "world/clumps.hpp"
#include "world/size_distribution.hpp"

namespace regolith {

namespace fs = std::filesystem;

namespace {

using namespace config_checks;

// ------------------------------------------------------------------------- named parameters
struct ParamRef {
  double* value = nullptr;        // a double field, or
  std::size_t* count = nullptr;   // the particle count
  std::string check;              // which part to validate after setting
};

const std::vector<std::string>& interaction_keys() {
  static const std::vector<std::string> k = {"friction",         "rolling_friction",
                                             "restitution",      "tangential_stiffness_ratio",
                                             "hysteretic_lambda", "surface_energy",
                                             "adhesive_distance", "adhesive_force_fraction"};
  return k;
}

double* interaction_field(Interaction& x, const std::string& k) {
  if (k == "friction" || k == "static_friction") return &x.friction;
  if (k == "rolling_friction") return &x.rolling_friction;
  if (k == "restitution") return &x.restitution;
  if (k == "tangential_stiffness_ratio") return &x.tangential_stiffness_ratio;
  if (k == "hysteretic_lambda") return &x.hysteretic_lambda;
  if (k == "surface_energy") return &x.surface_energy;
  if (k == "adhesive_distance") return &x.adhesive_distance;
  if (k == "adhesive_force_fraction") return &x.adhesive_force_fraction;
  return nullptr;
}

ParamRef param_ref(AorConfig& c, const std::string& name) {
  ParamRef r;
  const std::string wall = "wall_";
  if (name.compare(0, wall.size(), wall) == 0) {
    r.value = interaction_field(c.particle_wall, name.substr(wall.size()));
    r.check = "particle_wall";
  } else if ((r.value = interaction_field(c.particle_particle, name))) {
    r.check = "particle_particle";
  } else if (name == "youngs_modulus") {
    r.value = &c.material.youngs_modulus;
    r.check = "material";
  } else if (name == "poisson_ratio") {
    r.value = &c.material.poisson_ratio;
    r.check = "material";
  } else if (name == "density") {
    r.value = &c.material.density;
    r.check = "material";
  } else if (name == "gravity") {
    r.value = &c.gravity;
    r.check = "gravity";
  } else if (name == "d50") {
    r.value = &c.d50;
    r.check = "d50";
  } else if (name == "particles") {
    r.count = &c.particles;
    r.check = "particles";
  }
  return r;
}

// ------------------------------------------------------------------------------ run helpers
const char* kMethods[] = {"funnel", "funnel_lifted", "cylinder_lift"};

std::string resolve_path(const std::string& p) {
  if (p.empty()) return p;
  if (fs::path(p).is_absolute() || fs::exists(p)) return p;
#ifdef REGOLITH_SOURCE_DIR
  const std::string s = std::string(REGOLITH_SOURCE_DIR) + "/" + p;
  if (fs::exists(s)) return s;
#endif
  return p;
}

}  // namespace

// ===================================================================================== config
AorConfig::AorConfig() {
  // Seed 001, Table 1 (JSC-1A): grain density 2900 kg/m^3, E = 45 MPa, nu = 0.5.
  material.name = "jsc1a";
  material.density = 2900;
  material.youngs_modulus = 45e6;
  material.poisson_ratio = 0.5;
  // The ISO 4324 apparatus is metal; seed 001 gives no boundary material, steel is assumed.
  wall_material.name = "steel";
  wall_material.density = 7850;
  wall_material.youngs_modulus = 200e9;
  wall_material.poisson_ratio = 0.3;
  // Seed 001, Table 2 (particle-particle | particle-boundary). The rolling resistance is not in
  // Table 2; 0.2 is the lower end of the range of its Table 5. Adhesion values are carried but the
  // adhesion sub-model is off by default (see config/protocols/aor.yaml).
  particle_particle.friction = 0.7;
  particle_particle.restitution = 0.2;
  particle_particle.tangential_stiffness_ratio = 1.0;
  particle_particle.rolling_friction = 0.2;
  particle_particle.adhesive_distance = 1e-4;
  particle_particle.adhesive_force_fraction = 0.2;
  particle_wall = particle_particle;
  particle_wall.restitution = 0.3;
  particle_wall.adhesive_force_fraction = 0.0;
  // Seed 001 section 3.2's recommendation: Hertzian spring-dashpot (eqs. 10-14) with the linear
  // spring Coulomb limit (eqs. 18-20), and the linear spring rolling limit of every run (21-24).
  contact.normal = "hertz";
  contact.damping = "seed001";
  contact.tangential = "linear_coulomb";
  contact.rolling = "linear_spring_limit";
  contact.adhesion = "none";
  contact.bond = "none";
}

AorConfig AorConfig::from_yaml(const YAML::Node& n, const std::string& file) {
  AorConfig c;
  YamlSection top(n, "", file);
  top.str("method", c.method);
  {
    YamlSection g = top.sub("geometry");
    g.num("funnel_outlet_diameter", c.funnel_outlet_diameter);
    g.num("funnel_top_diameter", c.funnel_top_diameter);
    g.num("funnel_cone_height", c.funnel_cone_height);
    g.num("funnel_cylinder_height", c.funnel_cylinder_height);
    g.num("funnel_height", c.funnel_height);
    g.num("lift_gap_diameters", c.lift_gap_diameters);
    g.num("plate_diameter", c.plate_diameter);
    g.num("cylinder_diameter", c.cylinder_diameter);
    g.num("cylinder_height", c.cylinder_height);
    g.num("lift_speed", c.lift_speed);
    g.finish();
  }
  {
    YamlSection p = top.sub("particles");
    p.integer("count", c.particles);
    p.num("d50", c.d50);
    const YAML::Node psd = p.raw("size_distribution");
    if (psd && !psd.IsNull()) {
      if (!psd.IsMap()) p.fail(p.field("size_distribution"), "must be a map (a SizeDistribution)");
      c.size_distribution_yaml = YAML::Dump(psd);
    }
    p.str("shape", c.shape);
    p.str("fill_method", c.fill_method);
    p.num("fill_max_volume_fraction", c.fill_max_volume_fraction);
    p.finish();
    // A clump template path relative to the config file.
    if (c.shape != "sphere" && !file.empty()) c.shape = path_from_file_of(c.shape, file);
  }
  read_material(top.sub("material"), c.material);
  read_material(top.sub("wall_material"), c.wall_material);
  {
    YamlSection s = top.sub("contact");
    s.str("normal", c.contact.normal);
    s.str("damping", c.contact.damping);
    s.str("tangential", c.contact.tangential);
    s.str("rolling", c.contact.rolling);
    s.str("adhesion", c.contact.adhesion);
    s.str("bond", c.contact.bond);
    s.finish();
  }
  read_interaction(top.sub("particle_particle"), c.particle_particle);
  read_interaction(top.sub("particle_wall"), c.particle_wall);
  top.num("gravity", c.gravity);
  {
    YamlSection r = top.sub("run");
    r.integer("seed", c.seed);
    r.integer("threads", c.threads);
    r.num("time_step", c.time_step);
    r.num("time_step_safety", c.time_step_safety);
    r.num("settle_ke_per_particle", c.settle_ke_per_particle);
    r.num("stop_ke_per_particle", c.stop_ke_per_particle);
    r.num("min_settle_time", c.min_settle_time);
    r.num("stall_time", c.stall_time);
    r.num("max_time", c.max_time);
    r.num("check_interval", c.check_interval);
    r.num("progress_interval", c.progress_interval);
    r.finish();
  }
  {
    YamlSection m = top.sub("measure");
    AorMeasureOptions& o = c.measure;
    m.integer("num_sections", o.num_sections);
    m.num("section_half_thickness_d50", o.section_half_thickness_d50);
    m.num("bin_width_d50", o.bin_width_d50);
    m.num("crop_top_d50", o.crop_top_d50);
    m.num("crop_bottom_d50", o.crop_bottom_d50);
    m.num("min_fit_fraction", o.min_fit_fraction);
    m.num("welsch_c", o.welsch_c);
    m.integer("max_iterations", o.max_iterations);
    m.num("tolerance", o.tolerance);
    m.integer("min_points_per_side", o.min_points_per_side);
    m.finish();
  }
  {
    YamlSection o = top.sub("output");
    o.str("dir", c.output_dir);
    o.num("vtk_interval", c.vtk_interval);
    o.finish();
  }
  top.finish();
  validate_in_file(c, file);
  return c;
}

SizeDistribution AorConfig::size_distribution() const {
  if (size_distribution_yaml.empty()) return SizeDistribution::monodisperse(d50);
  return SizeDistribution::from_yaml_text(size_distribution_yaml, "particles.size_distribution");
}

std::string AorConfig::shape_path() const { return resolve_path(shape); }

AorConfig AorConfig::load(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not valid YAML: " + e.what());
  }
  return from_yaml(n, path);
}

std::string AorConfig::to_yaml() const {
  YAML::Emitter e;
  // numbers as the shortest text that reads back exactly; everything else as it is
  auto v = [](const auto& x) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(x)>>) return number_text(x);
    else return x;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "method" << YAML::Value << v(method);
  e << YAML::Key << "geometry" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "funnel_outlet_diameter" << YAML::Value << v(funnel_outlet_diameter);
  e << YAML::Key << "funnel_top_diameter" << YAML::Value << v(funnel_top_diameter);
  e << YAML::Key << "funnel_cone_height" << YAML::Value << v(funnel_cone_height);
  e << YAML::Key << "funnel_cylinder_height" << YAML::Value << v(funnel_cylinder_height);
  e << YAML::Key << "funnel_height" << YAML::Value << v(funnel_height);
  e << YAML::Key << "lift_gap_diameters" << YAML::Value << v(lift_gap_diameters);
  e << YAML::Key << "plate_diameter" << YAML::Value << v(plate_diameter);
  e << YAML::Key << "cylinder_diameter" << YAML::Value << v(cylinder_diameter);
  e << YAML::Key << "cylinder_height" << YAML::Value << v(cylinder_height);
  e << YAML::Key << "lift_speed" << YAML::Value << v(lift_speed);
  e << YAML::EndMap;
  e << YAML::Key << "particles" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "count" << YAML::Value << v((unsigned long long)particles);
  e << YAML::Key << "d50" << YAML::Value << v(d50);
  if (!size_distribution_yaml.empty())
    e << YAML::Key << "size_distribution" << YAML::Value << YAML::Load(size_distribution_yaml);
  e << YAML::Key << "shape" << YAML::Value << v(shape);
  e << YAML::Key << "fill_method" << YAML::Value << v(fill_method);
  e << YAML::Key << "fill_max_volume_fraction" << YAML::Value << v(fill_max_volume_fraction);
  e << YAML::EndMap;
  e << YAML::Key << "material" << YAML::Value;
  emit_material(e, material);
  e << YAML::Key << "wall_material" << YAML::Value;
  emit_material(e, wall_material);
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "normal" << YAML::Value << v(contact.normal);
  e << YAML::Key << "damping" << YAML::Value << v(contact.damping);
  e << YAML::Key << "tangential" << YAML::Value << v(contact.tangential);
  e << YAML::Key << "rolling" << YAML::Value << v(contact.rolling);
  e << YAML::Key << "adhesion" << YAML::Value << v(contact.adhesion);
  e << YAML::Key << "bond" << YAML::Value << v(contact.bond);
  e << YAML::EndMap;
  e << YAML::Key << "particle_particle" << YAML::Value;
  emit_interaction(e, particle_particle);
  e << YAML::Key << "particle_wall" << YAML::Value;
  emit_interaction(e, particle_wall);
  e << YAML::Key << "gravity" << YAML::Value << v(gravity);
  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "seed" << YAML::Value << v((unsigned long long)seed);
  e << YAML::Key << "threads" << YAML::Value << v(threads);
  e << YAML::Key << "time_step" << YAML::Value << v(time_step);
  e << YAML::Key << "time_step_safety" << YAML::Value << v(time_step_safety);
  e << YAML::Key << "settle_ke_per_particle" << YAML::Value << v(settle_ke_per_particle);
  e << YAML::Key << "stop_ke_per_particle" << YAML::Value << v(stop_ke_per_particle);
  e << YAML::Key << "min_settle_time" << YAML::Value << v(min_settle_time);
  e << YAML::Key << "stall_time" << YAML::Value << v(stall_time);
  e << YAML::Key << "max_time" << YAML::Value << v(max_time);
  e << YAML::Key << "check_interval" << YAML::Value << v(check_interval);
  e << YAML::Key << "progress_interval" << YAML::Value << v(progress_interval);
  e << YAML::EndMap;
  e << YAML::Key << "measure" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "num_sections" << YAML::Value << v(measure.num_sections);
  e << YAML::Key << "section_half_thickness_d50" << YAML::Value << v(measure.section_half_thickness_d50);
  e << YAML::Key << "bin_width_d50" << YAML::Value << v(measure.bin_width_d50);
  e << YAML::Key << "crop_top_d50" << YAML::Value << v(measure.crop_top_d50);
  e << YAML::Key << "crop_bottom_d50" << YAML::Value << v(measure.crop_bottom_d50);
  e << YAML::Key << "min_fit_fraction" << YAML::Value << v(measure.min_fit_fraction);
  e << YAML::Key << "welsch_c" << YAML::Value << v(measure.welsch_c);
  e << YAML::Key << "max_iterations" << YAML::Value << v(measure.max_iterations);
  e << YAML::Key << "tolerance" << YAML::Value << v(measure.tolerance);
  e << YAML::Key << "min_points_per_side" << YAML::Value << v(measure.min_points_per_side);
  e << YAML::EndMap;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dir" << YAML::Value << v(output_dir);
  e << YAML::Key << "vtk_interval" << YAML::Value << v(vtk_interval);
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::vector<std::string> AorConfig::parameter_names() {
  std::vector<std::string> v = interaction_keys();
  for (const auto& k : interaction_keys()) v.push_back("wall_" + k);
  for (const char* k : {"static_friction", "wall_static_friction", "youngs_modulus", "poisson_ratio",
                        "density", "gravity", "d50", "particles"})
    v.push_back(k);
  return v;
}

void AorConfig::set_parameter(const std::string& name, double value) {
  ParamRef r = param_ref(*this, name);
  if (!r.value && !r.count) {
    std::string list;
    for (const auto& n : parameter_names()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown parameter '" + name + "' (valid names: " + list + ")");
  }
  if (!finite(value)) bad(name, "must be a finite number (got " + number_text(value, 10) + ")");
  if (r.count) {
    if (!(value >= 1 && value == std::floor(value) && value < 1e9))
      bad(name, "must be a whole number >= 1 (got " + number_text(value, 10) + ")");
    *r.count = std::size_t(value);
    return;
  }
  const double old = *r.value;
  *r.value = value;
  try {
    if (r.check == "particle_particle") particle_particle.validate("particle_particle");
    else if (r.check == "particle_wall") particle_wall.validate("particle_wall");
    else if (r.check == "material") material.validate("material");
    else if (r.check == "gravity") positive(gravity, "gravity", "m/s^2");
    else if (r.check == "d50") positive(d50, "d50", "m");
  } catch (const std::invalid_argument& e) {
    *r.value = old;
    throw std::invalid_argument(name + " = " + number_text(value, 10) + " rejected: " + e.what());
  }
}

double AorConfig::get_parameter(const std::string& name) const {
  AorConfig& self = const_cast<AorConfig&>(*this);
  ParamRef r = param_ref(self, name);
  if (r.count) return double(*r.count);
  if (r.value) return *r.value;
  std::string list;
  for (const auto& n : parameter_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown parameter '" + name + "' (valid names: " + list + ")");
}

void AorConfig::validate() const {
  require(std::find(std::begin(kMethods), std::end(kMethods), method) != std::end(kMethods), "method",
          "must be funnel, funnel_lifted or cylinder_lift (got '" + method + "')");
  positive(funnel_outlet_diameter, "geometry.funnel_outlet_diameter", "m");
  positive(funnel_top_diameter, "geometry.funnel_top_diameter", "m");
  positive(funnel_cone_height, "geometry.funnel_cone_height", "m");
  non_negative(funnel_cylinder_height, "geometry.funnel_cylinder_height", "m");
  positive(funnel_height, "geometry.funnel_height", "m");
  positive(lift_gap_diameters, "geometry.lift_gap_diameters", "d50");
  positive(plate_diameter, "geometry.plate_diameter", "m");
  positive(cylinder_diameter, "geometry.cylinder_diameter", "m");
  positive(cylinder_height, "geometry.cylinder_height", "m");
  positive(lift_speed, "geometry.lift_speed", "m/s");
  require(funnel_top_diameter >= funnel_outlet_diameter, "geometry.funnel_top_diameter",
          "must be >= funnel_outlet_diameter");
  positive(d50, "particles.d50", "m");
  require(particles >= 10, "particles.count", "must be >= 10");
  require(shape == "sphere" || fs::exists(shape_path()), "particles.shape",
          "must be 'sphere' or the path of a clump template or shape-class mix YAML (not found: '" + shape + "')");
  if (shape != "sphere") {
    try {
      ClumpMix::load(shape_path());
    } catch (const std::invalid_argument& e) {
      require(false, "particles.shape", e.what());
    }
  }
  require(shape == "sphere" || size_distribution_yaml.empty(), "particles.size_distribution",
          "clump shapes are scaled to d50; a size distribution is supported for spheres only");
  require(fill_method == "lattice" || fill_method == "random" || fill_method == "auto", "particles.fill_method",
          "must be lattice, random or auto (got '" + fill_method + "')");
  require(finite(fill_max_volume_fraction) && fill_max_volume_fraction > 0 && fill_max_volume_fraction <= 0.6,
          "particles.fill_max_volume_fraction", "must lie in (0, 0.6]");
  const SizeDistribution psd = size_distribution();
  const double dmax = psd.max();
  if (method == "cylinder_lift") {
    require(cylinder_diameter > 2 * dmax, "geometry.cylinder_diameter", "must exceed two particle diameters");
    require(plate_diameter > cylinder_diameter, "geometry.plate_diameter", "must exceed cylinder_diameter");
  } else {
    require(funnel_outlet_diameter > 2 * dmax, "geometry.funnel_outlet_diameter",
            "must exceed two of the largest particle diameters (" + number_text(dmax, 6) + " m)");
    require(plate_diameter > funnel_outlet_diameter, "geometry.plate_diameter",
            "must exceed funnel_outlet_diameter");
    if (method == "funnel")
      require(funnel_height > dmax, "geometry.funnel_height", "must exceed the largest particle diameter");
  }
  material.validate("material");
  wall_material.validate("wall_material");
  particle_particle.validate("particle_particle");
  particle_wall.validate("particle_wall");
  try {
    ContactModel m(contact);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("contact: ") + e.what());
  }
  positive(gravity, "gravity", "m/s^2");
  require(threads >= 1, "run.threads", "must be >= 1");
  non_negative(time_step, "run.time_step", "s, 0 = automatic");
  require(finite(time_step_safety) && time_step_safety > 0 && time_step_safety <= 0.5, "run.time_step_safety",
          "must lie in (0, 0.5]");
  positive(settle_ke_per_particle, "run.settle_ke_per_particle", "J");
  positive(stop_ke_per_particle, "run.stop_ke_per_particle", "J");
  non_negative(min_settle_time, "run.min_settle_time", "s");
  positive(stall_time, "run.stall_time", "s");
  positive(max_time, "run.max_time", "s");
  positive(check_interval, "run.check_interval", "s");
  positive(progress_interval, "run.progress_interval", "s");
  non_negative(vtk_interval, "output.vtk_interval", "s, 0 = final frame only");
  const AorMeasureOptions& o = measure;
  require(o.num_sections >= 1, "measure.num_sections", "must be >= 1");
  positive(o.section_half_thickness_d50, "measure.section_half_thickness_d50", "d50");
  positive(o.bin_width_d50, "measure.bin_width_d50", "d50");
  non_negative(o.crop_top_d50, "measure.crop_top_d50", "d50");
  non_negative(o.crop_bottom_d50, "measure.crop_bottom_d50", "d50");
  require(finite(o.min_fit_fraction) && o.min_fit_fraction > 0 && o.min_fit_fraction < 1,
          "measure.min_fit_fraction", "must lie in (0, 1)");
  positive(o.welsch_c, "measure.welsch_c", "-");
  require(o.max_iterations >= 1, "measure.max_iterations", "must be >= 1");
  positive(o.tolerance, "measure.tolerance", "-");
  require(o.min_points_per_side >= 2, "measure.min_points_per_side", "must be >= 2");
}

// ============================================================================ progress lines
std::string format_aor_progress_line(const AorProgress& p) {
  std::ostringstream s;
  s.precision(9);
  s << "PROGRESS phase=" << (p.phase.empty() ? "?" : p.phase) << " t=" << p.simulated_time
    << " ke=" << p.kinetic_energy << " particles=" << p.particles << " settled=" << p.settled
    << " fraction=" << p.fraction_done;
  return s.str();
}

bool parse_aor_progress_line(const std::string& line, AorProgress& out) {
  AorProgress p;
  double particles = 0, settled = 0;
  if (!read_progress_line(line, p.phase,
                          {{"t", &p.simulated_time}, {"ke", &p.kinetic_energy}, {"particles", &particles},
                           {"settled", &settled}, {"fraction", &p.fraction_done}}))
    return false;
  p.particles = std::size_t(particles);
  p.settled = std::size_t(settled);
  out = p;
  return true;
}

// ============================================================================== result files
void write_aor_result_yaml(const AorResult& r, const std::string& path) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "ok" << YAML::Value << r.ok;
  e << YAML::Key << "error" << YAML::Value << r.error;
  e << YAML::Key << "angle_deg" << YAML::Value << r.angle_deg;
  e << YAML::Key << "angle_std_deg" << YAML::Value << r.angle_std_deg;
  e << YAML::Key << "particles" << YAML::Value << (unsigned long long)r.particles;
  e << YAML::Key << "simulated_time" << YAML::Value << r.simulated_time;
  e << YAML::Key << "wall_time" << YAML::Value << r.wall_time;
  e << YAML::Key << "steps" << YAML::Value << (unsigned long long)r.steps;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : r.warnings) e << w;
  e << YAML::EndSeq;
  e << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  for (const auto& kv : r.metrics) e << YAML::Key << kv.first << YAML::Value << kv.second;
  e << YAML::EndMap;
  const AorMeasurement& m = r.measurement;
  e << YAML::Key << "measurement" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mean_deg" << YAML::Value << m.mean_deg;
  e << YAML::Key << "std_deg" << YAML::Value << m.std_deg;
  e << YAML::Key << "profile_angle_deg" << YAML::Value << m.profile_angle_deg;
  e << YAML::Key << "d50_m" << YAML::Value << m.d50_m;
  e << YAML::Key << "apex_z_m" << YAML::Value << m.apex_z_m;
  e << YAML::Key << "pile_height_m" << YAML::Value << m.pile_height_m;
  e << YAML::Key << "crop_top_m" << YAML::Value << m.crop_top_m;
  e << YAML::Key << "crop_bottom_m" << YAML::Value << m.crop_bottom_m;
  e << YAML::Key << "fit_z_min_m" << YAML::Value << m.fit_z_min_m;
  e << YAML::Key << "fit_z_max_m" << YAML::Value << m.fit_z_max_m;
  e << YAML::Key << "crop_reduced" << YAML::Value << m.crop_reduced;
  e << YAML::Key << "n_particles" << YAML::Value << (unsigned long long)m.n_particles;
  e << YAML::Key << "n_particles_above_plate" << YAML::Value << (unsigned long long)m.n_particles_above_plate;
  e << YAML::Key << "n_sections" << YAML::Value << m.n_sections;
  e << YAML::Key << "n_sides_total" << YAML::Value << m.n_sides_total;
  e << YAML::Key << "n_sides_fitted" << YAML::Value << m.n_sides_fitted;
  e << YAML::Key << "n_sides_skipped" << YAML::Value << m.n_sides_skipped;
  e << YAML::Key << "representative_section" << YAML::Value << m.representative_section;
  e << YAML::Key << "representative_azimuth_rad" << YAML::Value << m.representative_azimuth_rad;
  e << YAML::Key << "side_angles_deg" << YAML::Value << YAML::Flow << m.side_angles_deg;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : m.warnings) e << w;
  e << YAML::EndSeq;
  e << YAML::Key << "sides" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : m.sides) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "section" << YAML::Value << s.section << YAML::Key << "side" << YAML::Value << s.side;
    e << YAML::Key << "azimuth_rad" << YAML::Value << s.azimuth_rad;
    e << YAML::Key << "slope" << YAML::Value << s.slope << YAML::Key << "intercept_m" << YAML::Value << s.intercept_m;
    e << YAML::Key << "angle_deg" << YAML::Value << s.angle_deg;
    e << YAML::Key << "r_min_m" << YAML::Value << s.r_min_m << YAML::Key << "r_max_m" << YAML::Value << s.r_max_m;
    e << YAML::Key << "n_points" << YAML::Value << s.n_points << YAML::Key << "n_inliers" << YAML::Value << s.n_inliers;
    e << YAML::Key << "iterations" << YAML::Value << s.iterations << YAML::Key << "converged" << YAML::Value
      << s.converged;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "profile" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : m.profile) e << YAML::Flow << YAML::BeginSeq << p.first << p.second << YAML::EndSeq;
  e << YAML::EndSeq;
  e << YAML::EndMap;
  e << YAML::EndMap;
  write_file_atomically(path, e.c_str(), "angle-of-repose result");  // readers never see half a file
}

AorResult read_aor_result_yaml(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read the result file: " + e.what());
  }
  AorResult r;
  try {
    auto d = [](const YAML::Node& x, double def = 0) { return x ? x.as<double>() : def; };
    r.ok = n["ok"].as<bool>();
    if (n["error"]) r.error = n["error"].as<std::string>();
    r.angle_deg = d(n["angle_deg"]);
    r.angle_std_deg = d(n["angle_std_deg"]);
    r.particles = n["particles"] ? n["particles"].as<std::size_t>() : 0;
    r.simulated_time = d(n["simulated_time"]);
    r.wall_time = d(n["wall_time"]);
    r.steps = n["steps"] ? n["steps"].as<std::uint64_t>() : 0;
    if (n["warnings"])
      for (const auto& w : n["warnings"]) r.warnings.push_back(w.as<std::string>());
    if (n["metrics"])
      for (const auto& kv : n["metrics"]) r.metrics[kv.first.as<std::string>()] = kv.second.as<double>();
    const YAML::Node m = n["measurement"];
    if (m) {
      AorMeasurement& a = r.measurement;
      a.mean_deg = d(m["mean_deg"]);
      a.std_deg = d(m["std_deg"]);
      a.profile_angle_deg = d(m["profile_angle_deg"]);
      a.d50_m = d(m["d50_m"]);
      a.apex_z_m = d(m["apex_z_m"]);
      a.pile_height_m = d(m["pile_height_m"]);
      a.crop_top_m = d(m["crop_top_m"]);
      a.crop_bottom_m = d(m["crop_bottom_m"]);
      a.fit_z_min_m = d(m["fit_z_min_m"]);
      a.fit_z_max_m = d(m["fit_z_max_m"]);
      a.crop_reduced = m["crop_reduced"] && m["crop_reduced"].as<bool>();
      a.n_particles = m["n_particles"] ? m["n_particles"].as<std::size_t>() : 0;
      a.n_particles_above_plate = m["n_particles_above_plate"] ? m["n_particles_above_plate"].as<std::size_t>() : 0;
      a.n_sections = m["n_sections"] ? m["n_sections"].as<int>() : 0;
      a.n_sides_total = m["n_sides_total"] ? m["n_sides_total"].as<int>() : 0;
      a.n_sides_fitted = m["n_sides_fitted"] ? m["n_sides_fitted"].as<int>() : 0;
      a.n_sides_skipped = m["n_sides_skipped"] ? m["n_sides_skipped"].as<int>() : 0;
      a.representative_section = m["representative_section"] ? m["representative_section"].as<int>() : -1;
      a.representative_azimuth_rad = d(m["representative_azimuth_rad"]);
      if (m["side_angles_deg"]) a.side_angles_deg = m["side_angles_deg"].as<std::vector<double>>();
      if (m["warnings"])
        for (const auto& w : m["warnings"]) a.warnings.push_back(w.as<std::string>());
      if (m["sides"])
        for (const auto& s : m["sides"]) {
          AorSideFit f;
          f.section = s["section"].as<int>();
          f.side = s["side"].as<int>();
          f.azimuth_rad = s["azimuth_rad"].as<double>();
          f.slope = s["slope"].as<double>();
          f.intercept_m = s["intercept_m"].as<double>();
          f.angle_deg = s["angle_deg"].as<double>();
          f.r_min_m = s["r_min_m"].as<double>();
          f.r_max_m = s["r_max_m"].as<double>();
          f.n_points = s["n_points"].as<int>();
          f.n_inliers = s["n_inliers"].as<int>();
          f.iterations = s["iterations"].as<int>();
          f.converged = s["converged"].as<bool>();
          a.sides.push_back(f);
        }
      if (m["profile"])
        for (const auto& p : m["profile"]) a.profile.emplace_back(p[0].as<double>(), p[1].as<double>());
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed result file: " + e.what());
  }
  return r;
}

std::string find_aor_tool(std::vector<std::string>* searched) {
  std::vector<std::string> cand;
  if (const char* b = std::getenv("REGOLITH_BIN_DIR"); b && *b) cand.push_back(std::string(b) + "/regolith_aor");
  const std::string exe = current_executable_path();
  if (!exe.empty()) {
    const std::string dir = fs::path(exe).parent_path().string();
    cand.push_back(dir + "/regolith_aor");
    cand.push_back(dir + "/devel/lib/regolith/regolith_aor");
    cand.push_back(dir + "/bin/regolith_aor");
  }
  if (searched) *searched = cand;
  for (const auto& c : cand)
    if (is_executable_file(c)) return c;
  return {};
}

// ================================================================================== batches
std::vector<AorResult> run_angle_of_repose_batch(const std::vector<AorConfig>& configs, int max_processes,
                                                 const AorBatchProgressFn& progress) {
  campaign::CampaignOptions local;
  local.max_processes = max_processes;
  return run_angle_of_repose_batch(configs, local, progress);
}

std::vector<AorResult> run_angle_of_repose_batch(const std::vector<AorConfig>& configs,
                                                 const campaign::CampaignOptions& campaign,
                                                 const AorBatchProgressFn& progress) {
  ToolBatchSpec spec;
  spec.tool_name = "regolith_aor";
  spec.tool = find_aor_tool(&spec.searched);
  spec.max_processes = campaign.max_processes;
  spec.campaign = campaign;
  return run_tool_batch<AorResult, AorConfig, AorProgress>(configs, spec, parse_aor_progress_line, progress,
                                                          read_aor_result_yaml);
}

}  // namespace regolith
