// The triaxial protocol: configuration (YAML, named parameters, validation), the run that drives a
// World through fill -> expand -> compact -> consolidate -> shear, the servo controls, the pressure
// membrane, the result file / CSV / progress-line formats of the regolith_triaxial tool and the
// process-parallel batch runner. See triaxial.hpp.
#include "protocols/triaxial.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "contact/kernel.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/wall.hpp"
#include "io/yaml_section.hpp"
#include "protocols/config_checks.hpp"
#include "protocols/process_batch.hpp"
#include "protocols/tool_batch.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"
#include "world/world.hpp"

namespace regolith {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

using namespace config_checks;

SizeDistribution config_psd(const TriaxialConfig& c) {
  if (c.size_distribution_yaml.empty()) {
    if (c.d_min == c.d_max) return SizeDistribution::monodisperse(c.d_min);
    return SizeDistribution::uniform(c.d_min, c.d_max, SizeBasis::Number);
  }
  YAML::Node n;
  try {
    n = YAML::Load(c.size_distribution_yaml);
  } catch (const YAML::Exception& e) {
    bad("sample.size_distribution", std::string("not valid YAML: ") + e.what());
  }
  return SizeDistribution::from_yaml(n, "sample.size_distribution");
}

}  // namespace

// ============================================================================ configuration
TriaxialConfig::TriaxialConfig() {
  // Seed 002 Table 1: porosity 0.38, bulk density 1640 kg/m^3 => grain density 1640 / (1 - 0.38)
  // = 2645 kg/m^3; friction 0.25. Its stiffnesses are PFC linear springs; the Hertz modulus here
  // (100 MPa, soft grains for a practical time step) is this suite's choice.
  material.name = "qhe";
  material.density = 2645;
  material.youngs_modulus = 1.0e8;
  material.poisson_ratio = 0.3;
  particle_particle.friction = 0.25;
  particle_particle.restitution = 0.5;
  particle_particle.rolling_friction = 0.0;
  platen.friction = 0.0;
  platen.restitution = 0.5;
  membrane.friction = 0.0;
  membrane.restitution = 0.5;
  contact.normal = "hertz";
  contact.damping = "restitution";
  // PFC's linear contact: a spring and a Coulomb slider without a tangential dashpot. The
  // mindlin_history model's dashpot shares the Coulomb cap and, with restitution 0.5, leaves dense
  // sphere packings with a peak friction angle near 10 deg whatever the friction (see the report).
  contact.tangential = "linear_coulomb";
  contact.rolling = "none";
  contact.adhesion = "none";
  contact.bond = "none";
}

TriaxialConfig TriaxialConfig::from_yaml(const YAML::Node& root, const std::string& file) {
  TriaxialConfig c;
  YamlSection top(root, "", file);
  {
    YamlSection s = top.sub("sample");
    s.num("height", c.height);
    s.num("diameter", c.diameter);
    s.num("d_min", c.d_min);
    s.num("d_max", c.d_max);
    const YAML::Node psd = s.raw("size_distribution");
    if (psd && !psd.IsNull()) {
      YAML::Emitter e;
      e << psd;
      c.size_distribution_yaml = e.c_str();
    }
    s.num("porosity", c.porosity);
    s.integer("particles", c.particles);
    s.finish();
  }
  read_material(top.sub("material"), c.material);
  read_interaction(top.sub("particle_particle"), c.particle_particle);
  read_interaction(top.sub("platen"), c.platen);
  read_interaction(top.sub("membrane"), c.membrane);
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
  {
    const YAML::Node b = top.raw("bond");
    try {
      c.bond.read_yaml(b, "bond");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument((file.empty() ? "" : file + ": ") + e.what());
    }
  }
  {
    YamlSection s = top.sub("confinement");
    s.num("confining_stress", c.confining_stress);
    s.str("lateral", c.lateral);
    s.num("servo_gain", c.servo_gain);
    s.num("servo_max_strain_rate", c.servo_max_strain_rate);
    s.num("servo_tolerance", c.servo_tolerance);
    s.num("gravity", c.gravity);
    s.num("membrane_cell", c.membrane_cell);
    s.str("axial_measurement", c.axial_measurement);
    s.finish();
  }
  {
    YamlSection s = top.sub("preparation");
    s.num("prep_friction", c.prep_friction);
    s.num("initial_scale", c.initial_scale);
    s.num("expansion_time", c.expansion_time);
    s.num("compact_strain_rate", c.compact_strain_rate);
    s.num("equilibrium_ke_ratio", c.equilibrium_ke_ratio);
    s.num("min_phase_time", c.min_phase_time);
    s.num("max_phase_time", c.max_phase_time);
    s.finish();
  }
  {
    YamlSection s = top.sub("shear");
    s.num("axial_strain_rate", c.axial_strain_rate);
    s.num("inertial_number", c.inertial_number);
    s.num("max_axial_strain", c.max_axial_strain);
    s.num("output_strain_interval", c.output_strain_interval);
    s.num("residual_strain_window", c.residual_strain_window);
    s.finish();
  }
  {
    YamlSection s = top.sub("run");
    s.integer("seed", c.seed);
    double t = c.threads;
    s.num("threads", t);
    c.threads = int(t);
    s.num("time_step", c.time_step);
    s.num("time_step_safety", c.time_step_safety);
    s.num("progress_interval", c.progress_interval);
    s.str("output_dir", c.output_dir);
    s.finish();
  }
  top.finish();
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((file.empty() ? "" : file + ": ") + e.what());
  }
  return c;
}

TriaxialConfig TriaxialConfig::load(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return from_yaml(n, path);
}

std::string TriaxialConfig::to_yaml() const {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "sample" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "height" << YAML::Value << number_text(height) << YAML::Key << "diameter" << YAML::Value << number_text(diameter);
  e << YAML::Key << "d_min" << YAML::Value << number_text(d_min) << YAML::Key << "d_max" << YAML::Value << number_text(d_max);
  if (!size_distribution_yaml.empty()) e << YAML::Key << "size_distribution" << YAML::Value << YAML::Load(size_distribution_yaml);
  e << YAML::Key << "porosity" << YAML::Value << number_text(porosity) << YAML::Key << "particles" << YAML::Value << particles;
  e << YAML::EndMap;
  e << YAML::Key << "material" << YAML::Value;
  emit_material(e, material);
  e << YAML::Key << "particle_particle" << YAML::Value;
  emit_interaction(e, particle_particle);
  e << YAML::Key << "platen" << YAML::Value;
  emit_interaction(e, platen);
  e << YAML::Key << "membrane" << YAML::Value;
  emit_interaction(e, membrane);
  e << YAML::Key << "contact" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "normal" << YAML::Value
    << contact.normal << YAML::Key << "damping" << YAML::Value << contact.damping << YAML::Key << "tangential"
    << YAML::Value << contact.tangential << YAML::Key << "rolling" << YAML::Value << contact.rolling << YAML::Key
    << "adhesion" << YAML::Value << contact.adhesion << YAML::Key << "bond" << YAML::Value << contact.bond
    << YAML::EndMap;
  e << YAML::Key << "bond" << YAML::Value << YAML::Load(bond.to_yaml());
  e << YAML::Key << "confinement" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "confining_stress" << YAML::Value << number_text(confining_stress);
  e << YAML::Key << "lateral" << YAML::Value << lateral;
  e << YAML::Key << "servo_gain" << YAML::Value << number_text(servo_gain);
  e << YAML::Key << "servo_max_strain_rate" << YAML::Value << number_text(servo_max_strain_rate);
  e << YAML::Key << "servo_tolerance" << YAML::Value << number_text(servo_tolerance);
  e << YAML::Key << "gravity" << YAML::Value << number_text(gravity);
  e << YAML::Key << "membrane_cell" << YAML::Value << number_text(membrane_cell);
  e << YAML::Key << "axial_measurement" << YAML::Value << axial_measurement;
  e << YAML::EndMap;
  e << YAML::Key << "preparation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "prep_friction" << YAML::Value << number_text(prep_friction);
  e << YAML::Key << "initial_scale" << YAML::Value << number_text(initial_scale);
  e << YAML::Key << "expansion_time" << YAML::Value << number_text(expansion_time);
  e << YAML::Key << "compact_strain_rate" << YAML::Value << number_text(compact_strain_rate);
  e << YAML::Key << "equilibrium_ke_ratio" << YAML::Value << number_text(equilibrium_ke_ratio);
  e << YAML::Key << "min_phase_time" << YAML::Value << number_text(min_phase_time);
  e << YAML::Key << "max_phase_time" << YAML::Value << number_text(max_phase_time);
  e << YAML::EndMap;
  e << YAML::Key << "shear" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "axial_strain_rate" << YAML::Value << number_text(axial_strain_rate);
  e << YAML::Key << "inertial_number" << YAML::Value << number_text(inertial_number);
  e << YAML::Key << "max_axial_strain" << YAML::Value << number_text(max_axial_strain);
  e << YAML::Key << "output_strain_interval" << YAML::Value << number_text(output_strain_interval);
  e << YAML::Key << "residual_strain_window" << YAML::Value << number_text(residual_strain_window);
  e << YAML::EndMap;
  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "seed" << YAML::Value << seed << YAML::Key << "threads" << YAML::Value << threads;
  e << YAML::Key << "time_step" << YAML::Value << number_text(time_step);
  e << YAML::Key << "time_step_safety" << YAML::Value << number_text(time_step_safety);
  e << YAML::Key << "progress_interval" << YAML::Value << number_text(progress_interval);
  e << YAML::Key << "output_dir" << YAML::Value << output_dir;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

namespace {
struct ParamRef {
  double* d = nullptr;
  std::size_t* count = nullptr;
};
ParamRef param_ref(TriaxialConfig& c, const std::string& k) {
  ParamRef r;
  if (k == "friction") r.d = &c.particle_particle.friction;
  else if (k == "rolling_friction") r.d = &c.particle_particle.rolling_friction;
  else if (k == "restitution") r.d = &c.particle_particle.restitution;
  else if (k == "tangential_stiffness_ratio") r.d = &c.particle_particle.tangential_stiffness_ratio;
  else if (k == "wall_friction") r.d = &c.platen.friction;
  else if (k == "youngs_modulus") r.d = &c.material.youngs_modulus;
  else if (k == "poisson_ratio") r.d = &c.material.poisson_ratio;
  else if (k == "density") r.d = &c.material.density;
  else if (k == "porosity") r.d = &c.porosity;
  else if (k == "confining_stress") r.d = &c.confining_stress;
  else if (k == "d_min") r.d = &c.d_min;
  else if (k == "d_max") r.d = &c.d_max;
  else if (k == "height") r.d = &c.height;
  else if (k == "diameter") r.d = &c.diameter;
  else if (k == "particles") r.count = &c.particles;
  else if (k == "axial_strain_rate") r.d = &c.axial_strain_rate;
  else if (k == "inertial_number") r.d = &c.inertial_number;
  else if (k == "max_axial_strain") r.d = &c.max_axial_strain;
  else if (k == "gravity") r.d = &c.gravity;
  else if (k == "prep_friction") r.d = &c.prep_friction;
  else if (k == "servo_gain") r.d = &c.servo_gain;
  else if (k.rfind("bond_", 0) == 0) r.d = c.bond.field(k.substr(5));
  return r;
}
}  // namespace

std::vector<std::string> TriaxialConfig::parameter_names() {
  std::vector<std::string> n = {"friction",          "rolling_friction", "restitution",     "tangential_stiffness_ratio",
                                "wall_friction",     "youngs_modulus",   "poisson_ratio",   "density",
                                "porosity",          "confining_stress", "d_min",           "d_max",
                                "d_scale",           "height",           "diameter",        "particles",
                                "axial_strain_rate", "inertial_number",  "max_axial_strain", "gravity",
                                "prep_friction",     "servo_gain"};
  for (const auto& b : ParallelBondParams::names()) n.push_back("bond_" + b);
  return n;
}

void TriaxialConfig::set_parameter(const std::string& name, double value) {
  if (!std::isfinite(value) && name.rfind("bond_", 0) != 0) bad(name, "must be a finite number");
  if (name == "d_scale") {
    positive(value, name, "-");
    TriaxialConfig copy = *this;
    copy.d_min *= value;
    copy.d_max *= value;
    copy.validate();
    *this = copy;
    return;
  }
  TriaxialConfig copy = *this;
  ParamRef r = param_ref(copy, name);
  if (!r.d && !r.count) {
    std::string list;
    for (const auto& n : parameter_names()) list += (list.empty() ? "" : ", ") + n;
    bad(name, "unknown parameter (known: " + list + ")");
  }
  if (r.count) {
    require(value >= 0 && value == std::floor(value), name, "must be a non-negative integer");
    *r.count = std::size_t(value);
  } else {
    *r.d = value;
  }
  if (name == "wall_friction") copy.membrane.friction = value;
  copy.validate();
  *this = copy;
}

double TriaxialConfig::get_parameter(const std::string& name) const {
  if (name == "d_scale") return 1.0;
  TriaxialConfig copy = *this;
  ParamRef r = param_ref(copy, name);
  if (r.count) return double(*r.count);
  if (!r.d) bad(name, "unknown parameter");
  return *r.d;
}

namespace {
// The sample's sphere count: sample.particles, or (0) the count that fills the cell at the
// configured porosity with spheres of the size distribution's mean volume.
std::size_t sample_sphere_count(const TriaxialConfig& c, const SizeDistribution& psd) {
  if (c.particles) return c.particles;
  const double R = 0.5 * c.diameter;
  const double vcell = kPi * R * R * c.height, vmean = kPi / 6 * psd.moment(3);
  return std::size_t(std::lround((1 - c.porosity) * vcell / vmean));
}
}  // namespace

void TriaxialConfig::validate() const {
  positive(height, "sample.height", "m");
  positive(diameter, "sample.diameter", "m");
  positive(d_min, "sample.d_min", "m");
  positive(d_max, "sample.d_max", "m");
  require(d_max >= d_min, "sample.d_max", "must be >= sample.d_min");
  require(finite(porosity) && porosity > 0.2 && porosity < 0.7, "sample.porosity", "must lie in (0.2, 0.7)");
  const SizeDistribution psd = config_psd(*this);
  require(psd.max() < 0.25 * diameter, "sample.d_max",
          "the largest sphere must be below a quarter of the sample diameter");
  require(sample_sphere_count(*this, psd) >= 20, "sample.particles",
          particles ? "must be 0 (from the porosity) or at least 20"
                    : "the cell holds fewer than 20 spheres at this porosity and size distribution");
  material.validate("material");
  particle_particle.validate("particle_particle");
  platen.validate("platen");
  membrane.validate("membrane");
  {
    ContactModelSpec s = contact;
    if (s.bond != "none" && s.bond != "parallel_bond")
      bad("contact.bond", "must be none or parallel_bond (got '" + s.bond + "')");
    ContactModel probe(s);  // names and combinations, through the registry
    (void)probe;
  }
  bond.validate("bond");
  positive(confining_stress, "confinement.confining_stress", "Pa");
  require(lateral == "servo_cylinder" || lateral == "pressure_membrane", "confinement.lateral",
          "must be servo_cylinder or pressure_membrane (got '" + lateral + "')");
  require(finite(servo_gain) && servo_gain > 0 && servo_gain <= 1, "confinement.servo_gain", "must lie in (0, 1]");
  positive(servo_max_strain_rate, "confinement.servo_max_strain_rate", "1/s");
  require(finite(servo_tolerance) && servo_tolerance > 0 && servo_tolerance < 0.5, "confinement.servo_tolerance",
          "must lie in (0, 0.5)");
  non_negative(gravity, "confinement.gravity", "m/s^2");
  require(axial_measurement == "mean" || axial_measurement == "top", "confinement.axial_measurement",
          "must be mean or top (got '" + axial_measurement + "')");
  require(finite(membrane_cell) && membrane_cell >= 0.5 && membrane_cell <= 4, "confinement.membrane_cell",
          "must lie in [0.5, 4] mean diameters");
  require(finite(prep_friction) && prep_friction < 10, "preparation.prep_friction", "must be < 10 (< 0: the test friction)");
  require(finite(initial_scale) && initial_scale >= 0.3 && initial_scale <= 1, "preparation.initial_scale",
          "must lie in [0.3, 1]");
  positive(expansion_time, "preparation.expansion_time", "s");
  positive(compact_strain_rate, "preparation.compact_strain_rate", "1/s");
  positive(equilibrium_ke_ratio, "preparation.equilibrium_ke_ratio", "-");
  non_negative(min_phase_time, "preparation.min_phase_time", "s");
  require(finite(max_phase_time) && max_phase_time > min_phase_time, "preparation.max_phase_time",
          "must exceed preparation.min_phase_time");
  non_negative(axial_strain_rate, "shear.axial_strain_rate", "1/s");
  require(axial_strain_rate > 0 || (finite(inertial_number) && inertial_number > 0), "shear.inertial_number",
          "must be > 0 when shear.axial_strain_rate is 0");
  require(finite(max_axial_strain) && max_axial_strain > 0 && max_axial_strain < 0.5, "shear.max_axial_strain",
          "must lie in (0, 0.5)");
  require(finite(output_strain_interval) && output_strain_interval > 0 && output_strain_interval < max_axial_strain,
          "shear.output_strain_interval", "must lie in (0, max_axial_strain)");
  require(finite(residual_strain_window) && residual_strain_window > 0 && residual_strain_window <= max_axial_strain,
          "shear.residual_strain_window", "must lie in (0, max_axial_strain]");
  require(threads >= 1 && threads <= 256, "run.threads", "must lie in [1, 256]");
  non_negative(time_step, "run.time_step", "s");
  require(finite(time_step_safety) && time_step_safety > 0 && time_step_safety <= 0.5, "run.time_step_safety",
          "must lie in (0, 0.5]");
  positive(progress_interval, "run.progress_interval", "s");
}

std::vector<TriaxialConfig> triaxial_configs_for_stresses(const TriaxialConfig& base,
                                                          const std::vector<double>& stresses) {
  std::vector<TriaxialConfig> out;
  for (double s : stresses) {
    TriaxialConfig c = base;
    c.set_parameter("confining_stress", s);
    out.push_back(c);
  }
  return out;
}

// ============================================================================ the run
namespace {

// Normal force of one particle-wall contact from its overlap, by the world's normal law: the
// elastic part and the dashpot (as contact/kernel.hpp computes them), and the tangent stiffness.
struct WallNormalLaw {
  NormalModel model = NormalModel::Hertz;
  PairCoeffs pc;
  double e_particle = 0, e_wall = 0;
  double force(double s, double r, double m, double sdot, double& k) const {
    if (!(s > 0)) {
      k = 0;
      return 0;
    }
    double f = 0;
    if (model == NormalModel::Hertz) {
      const double KH = 4.0 / 3.0 * pc.e_star * std::sqrt(r), sq = std::sqrt(s);
      f = KH * s * sq + pc.damping * std::sqrt(m * KH) * std::sqrt(sq) * sdot;
      k = 1.5 * KH * sq;
    } else {
      const double ki = e_particle * 2 * r, kw = e_wall * 2 * r, K = ki * kw / (ki + kw);
      f = K * s + (model == NormalModel::LinearDashpot ? pc.damping * std::sqrt(m * K) * sdot : 0.0);
      k = K;
    }
    return std::max(f, 0.0);
  }
};

// Flexible boundary: the confining pressure on the outermost particle of each cell of an (angle,
// height) grid over the lateral surface, each pushed radially inwards by pressure x cell area. The
// membrane radius is the mean outer extent (rho + r) of those particles.
class PressureMembrane : public ForceHook {
 public:
  PressureMembrane(double pressure, double cell) : pressure_(pressure), cell_(cell) {}
  double z_bot = 0, z_top = 0;
  double radius() const { return radius_; }
  std::size_t loaded() const { return loaded_; }
  std::string name() const override { return "pressure_membrane"; }
  void add_forces(World& w, double) override {
    Particles& p = w.particles();
    const double H = z_top - z_bot;
    if (!(H > 0) || p.size() == 0) return;
    const double Rg = radius_ > 0 ? radius_ : guess_radius(p);
    const int nt = std::max(6, int(std::lround(2 * kPi * Rg / cell_)));
    const int nz = std::max(1, int(std::lround(H / cell_)));
    best_.assign(std::size_t(nt) * nz, -1);
    ext_.assign(std::size_t(nt) * nz, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      const double rho = std::hypot(x.x(), x.y());
      const double th = std::atan2(x.y(), x.x());
      int a = int(std::floor((th + kPi) / (2 * kPi) * nt));
      a = std::clamp(a, 0, nt - 1);
      int b = int(std::floor((x.z() - z_bot) / H * nz));
      b = std::clamp(b, 0, nz - 1);
      const std::size_t k = std::size_t(b) * nt + a;
      const double e = rho + p.radius[i];
      if (best_[k] < 0 || e > ext_[k]) {
        best_[k] = long(i);
        ext_[k] = e;
      }
    }
    double sum = 0;
    std::size_t filled = 0;
    for (std::size_t k = 0; k < best_.size(); ++k)
      if (best_[k] >= 0) {
        sum += ext_[k];
        ++filled;
      }
    if (!filled) return;
    radius_ = sum / double(filled);
    // the load of an empty cell (a gap between spheres) goes to the others: the total is exact
    const double area = 2 * kPi * radius_ * H / double(filled);
    loaded_ = filled;
    for (std::size_t k = 0; k < best_.size(); ++k) {
      if (best_[k] < 0) continue;
      const std::size_t i = std::size_t(best_[k]);
      const Vec3& x = p.x[i];
      const double rho = std::hypot(x.x(), x.y());
      if (!(rho > 0)) continue;
      const Vec3 er(x.x() / rho, x.y() / rho, 0);
      p.f[i] -= pressure_ * area * er;
    }
    force_total_ = pressure_ * area * double(filled);
  }
  // Lateral stress it applies (the pressure, over the cells that hold a particle).
  double lateral_stress(double H) const {
    return radius_ > 0 && H > 0 ? force_total_ / (2 * kPi * radius_ * H) : 0.0;
  }

 private:
  double guess_radius(const Particles& p) const {
    double m = 0;
    for (std::size_t i = 0; i < p.size(); ++i) m = std::max(m, std::hypot(p.x[i].x(), p.x[i].y()) + p.radius[i]);
    return m;
  }
  double pressure_, cell_, radius_ = 0, force_total_ = 0;
  std::size_t loaded_ = 0;
  std::vector<long> best_;
  std::vector<double> ext_;
};

struct Stresses {
  double top = 0, bot = 0, axial = 0, lateral = 0, mean = 0;
  double k_top = 0, k_bot = 0, k_lat = 0;  // summed contact stiffness on each wall (N/m)
  double radius = 0, height = 0;
};

class Runner {
 public:
  Runner(const TriaxialConfig& c, const TriaxialProgressFn& progress, TriaxialResult& res)
      : c_(c), progress_(progress), res_(res), s3_(c.confining_stress) {}

  void run() {
    res_.confining_stress = s3_;
    res_.porosity_target = c_.porosity;
    build();
    expand();
    compact();
    consolidate();
    shear();
    finish();
  }

  void write_outputs() {
    if (c_.output_dir.empty()) return;
    try {
      fs::create_directories(c_.output_dir);
      std::ofstream(c_.output_dir + "/config.yaml") << c_.to_yaml();
      write_triaxial_curve_csv(res_, c_.output_dir + "/curve.csv");
      if (!res_.snapshot.empty()) write_triaxial_snapshot_csv(res_, c_.output_dir + "/particles.csv");
    } catch (const std::exception& e) {
      res_.warnings.push_back(std::string("output: ") + e.what());
    }
  }

 private:
  // ------------------------------------------------------------------ set-up
  void build() {
    phase_ = "fill";
    psd_ = config_psd(c_);
    const double R = 0.5 * c_.diameter, H = c_.height;
    const double vcell = kPi * R * R * H;
    const double vmean = kPi / 6 * psd_.moment(3);
    const std::size_t n = sample_sphere_count(c_, psd_);  // (validate() refused fewer than 20)
    d50_ = psd_.d50();
    vmean_ = vmean;
    // the random fill at initial_scale of the final radii
    const double s0 = c_.initial_scale;
    SizeDistribution small;
    if (c_.size_distribution_yaml.empty())
      small = c_.d_min == c_.d_max ? SizeDistribution::monodisperse(c_.d_min * s0)
                                   : SizeDistribution::uniform(c_.d_min * s0, c_.d_max * s0, SizeBasis::Number);
    else {
      std::vector<double> d = psd_.sample(4096, c_.seed + 17);
      for (auto& x : d) x *= s0;
      small = SizeDistribution::discrete(d, std::vector<double>(d.size(), 1.0), SizeBasis::Number);
    }
    InsertionOptions io;
    io.count = n;
    io.seed = c_.seed;
    io.method = InsertionOptions::Method::Auto;
    const InsertionResult ins = fill_region(Region::cylinder(Vec3::Zero(), R, H), small, io);
    if (!ins.complete()) bad("sample", "could not place the spheres: " + ins.shortfall);
    // final radii: the fill's / s0, scaled so that the solid volume is exactly the target's
    double vs = 0;
    for (double r : ins.radius) vs += 4.0 / 3.0 * kPi * std::pow(r / s0, 3);
    const double fix = std::cbrt((1 - c_.porosity) * vcell / vs);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.threads = c_.threads;
    ws.time_step = c_.time_step;
    ws.time_step_safety = c_.time_step_safety;
    w_ = World(ws);
    Material grain = c_.material;
    Material plate = c_.material, memb = c_.material;
    plate.name = "platen";
    memb.name = "membrane";
    w_.materials().add(grain);
    w_.materials().add(plate);
    w_.materials().add(memb);
    set_friction(0.0, 0.0);
    ContactModelSpec spec = c_.contact;
    spec.bond = "none";  // bonds act through the ParallelBondModel hook; the kernel's fast path stays on
    w_.set_contact_model(spec);
    bot_ = &w_.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
    bot_->name = "bottom_plate";
    bot_->material = 1;
    top_ = &w_.emplace_wall<PlaneWall>(Vec3(0, 0, H), -Vec3::UnitZ());
    top_->name = "top_plate";
    top_->material = 1;
    cyl_ = &w_.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), R, true);
    cyl_->name = "cylinder";
    cyl_->material = 2;
    target_r_.resize(ins.placed());
    for (std::size_t i = 0; i < ins.placed(); ++i) {
      w_.add_sphere(ins.x[i], ins.radius[i], 0);
      target_r_[i] = ins.radius[i] / s0 * fix;  // ids are the insertion order 0..n-1
    }
    scale_ = s0 / fix;  // current radius / final radius
    vsolid_ = (1 - c_.porosity) * vcell;
    res_.particles = w_.particles().size();
    init_world();
    law_.model = w_.contact_model().normal;
    report(true);
  }

  void set_friction(double mu, double mu_r) {
    Interaction pp = c_.particle_particle;
    pp.friction = mu;
    pp.rolling_friction = mu_r;
    MaterialTable& mt = w_.materials();
    mt.set_default_interaction(pp);
    mt.set_interaction(0, 0, pp);
    mt.set_interaction(0, 1, c_.platen);
    mt.set_interaction(0, 2, c_.membrane);
    mt.set_interaction(1, 1, c_.platen);
    mt.set_interaction(2, 2, c_.membrane);
    mt.set_interaction(1, 2, c_.membrane);
  }

  // (Re)initialise after a change of materials, radii or bonds: the contact table, time step
  // (bonds included), neighbour lists.
  void init_world() {
    w_.settings().time_step = c_.time_step;
    w_.initialise();
    if (bonds_ && bonds_->intact() > 0) {
      const double tb = c_.time_step_safety * bonds_->critical_time_step(w_.particles());
      if (tb < w_.dt()) {
        w_.settings().time_step = tb;
        w_.initialise();
      }
    }
    law_.model = w_.contact_model().normal;
    law_.e_particle = c_.material.youngs_modulus;
    law_.e_wall = c_.material.youngs_modulus;
    built_at_ = w_.neighbors().builds();
    grown_since_build_ = 0;
  }

  // ------------------------------------------------------------------ measurements
  Stresses measure() {
    Stresses s;
    const Particles& p = w_.particles();
    const double zb = bot_->point().z(), zt = top_->point().z();
    s.height = zt - zb;
    const bool memb = membrane_ != nullptr;
    s.radius = memb ? membrane_->radius() : cyl_->radius();
    const double A = kPi * s.radius * s.radius;
    s.top = top_->force.z() / A;
    s.bot = -bot_->force.z() / A;
    s.axial = c_.axial_measurement == "top" ? s.top : 0.5 * (s.top + s.bot);
    const PairCoeffs& pw = w_.contact_model().pair(0, 1);
    const PairCoeffs& pm = w_.contact_model().pair(0, 2);
    WallNormalLaw lp = law_, lm = law_;
    lp.pc = pw;
    lm.pc = pm;
    const double R = cyl_->radius(), Rdot = cyl_->radial_velocity();
    const double vb = bot_->velocity.z(), vt = top_->velocity.z();
    double flat = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      const double r = p.radius[i], m = p.mass[i];
      double k = 0;
      if (x.z() - zb < r) {
        lp.force(r - (x.z() - zb), r, m, -(p.v[i].z() - vb), k);
        s.k_bot += k;
      }
      if (zt - x.z() < r) {
        lp.force(r - (zt - x.z()), r, m, p.v[i].z() - vt, k);
        s.k_top += k;
      }
      if (!memb) {
        const double rho = std::hypot(x.x(), x.y());
        const double ov = r + rho - R;
        if (ov > 0 && rho > 0) {
          const double vr = (p.v[i].x() * x.x() + p.v[i].y() * x.y()) / rho;
          flat += lm.force(ov, r, m, vr - Rdot, k);
          s.k_lat += k;
        }
      }
    }
    s.lateral = memb ? membrane_->lateral_stress(s.height) : flat / (2 * kPi * R * s.height);
    s.mean = (s.axial + 2 * s.lateral) / 3;
    return s;
  }

  double solid_volume() const {
    double v = 0;
    for (double r : w_.particles().radius) v += 4.0 / 3.0 * kPi * r * r * r;
    return v;
  }
  double porosity(const Stresses& s) const { return 1 - solid_volume() / (kPi * s.radius * s.radius * s.height); }
  // Porosity of the core, one largest diameter away from every boundary (the cell porosity counts
  // the looser layers along the walls, which are thick when the spheres are scaled up): the
  // fraction of a regular grid of points (spacing d_min / 5) in the core that no sphere covers.
  double core_porosity(const Stresses& s) const {
    const Particles& p = w_.particles();
    const double m = psd_.max(), zb = bot_->point().z() + m, zt = top_->point().z() - m, rc = s.radius - m;
    if (!(zt > zb && rc > 0) || p.size() == 0) return NAN;
    double rmax = 0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    const double cell = 2 * rmax, lo = -s.radius - cell, zlo = bot_->point().z() - cell;
    const int nx = int(2 * (s.radius + cell) / cell) + 1, nz = int((top_->point().z() - zlo + cell) / cell) + 1;
    std::vector<std::vector<std::uint32_t>> bins(std::size_t(nx) * nx * nz);
    auto bin = [&](double x, double y, double z) {
      const int a = std::clamp(int((x - lo) / cell), 0, nx - 1), b = std::clamp(int((y - lo) / cell), 0, nx - 1),
                c = std::clamp(int((z - zlo) / cell), 0, nz - 1);
      return (std::size_t(c) * nx + b) * nx + a;
    };
    for (std::size_t i = 0; i < p.size(); ++i) bins[bin(p.x[i].x(), p.x[i].y(), p.x[i].z())].push_back(std::uint32_t(i));
    const double h = psd_.min() / 5;
    std::size_t inside = 0, total = 0;
    for (double z = zb + 0.5 * h; z < zt; z += h)
      for (double y = -rc + 0.5 * h; y < rc; y += h)
        for (double x = -rc + 0.5 * h; x < rc; x += h) {
          if (x * x + y * y > rc * rc) continue;
          ++total;
          const int a = std::clamp(int((x - lo) / cell), 0, nx - 1), b = std::clamp(int((y - lo) / cell), 0, nx - 1),
                    c = std::clamp(int((z - zlo) / cell), 0, nz - 1);
          bool hit = false;
          for (int dc = -1; dc <= 1 && !hit; ++dc)
            for (int db = -1; db <= 1 && !hit; ++db)
              for (int da = -1; da <= 1 && !hit; ++da) {
                const int A = a + da, B = b + db, C = c + dc;
                if (A < 0 || B < 0 || C < 0 || A >= nx || B >= nx || C >= nz) continue;
                for (std::uint32_t i : bins[(std::size_t(C) * nx + B) * nx + A]) {
                  const Vec3 d = p.x[i] - Vec3(x, y, z);
                  if (d.squaredNorm() < p.radius[i] * p.radius[i]) {
                    hit = true;
                    break;
                  }
                }
              }
          if (hit) ++inside;
        }
    return total ? 1 - double(inside) / double(total) : NAN;
  }
  // Translational kinetic energy per particle / (sigma3 x mean particle volume): rattlers may spin
  // for ever (nothing brakes a free sphere's spin), so rotation is left out.
  double ke_ratio() const {
    const Particles& p = w_.particles();
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
    return e / double(p.size()) / (s3_ * vmean_);
  }

  // ------------------------------------------------------------------ servo controls
  // PI servo of one wall. The proportional part is PFC's: the speed that would correct servo_gain
  // of the stress error in one step, given the summed contact stiffness on the wall; the integral
  // part (integral time 200 steps) removes the lag a moving target (a dilating
  // sample) would leave. Speeds capped at servo_max_strain_rate x length (no wind-up beyond).
  struct Servo {
    double integral = 0;
    void reset() { integral = 0; }
  };
  double servo_speed(Servo& sv, double err_stress, double area, double k_sum, double length) const {
    const double vmax = c_.servo_max_strain_rate * length;
    if (!(k_sum > 0)) {  // nothing touches: close in at full speed (or retreat)
      sv.integral = 0;
      return err_stress > 0 ? vmax : -vmax;
    }
    const double vp = c_.servo_gain * err_stress * area / (k_sum * w_.dt());
    sv.integral = std::clamp(sv.integral + vp / kServoIntegralSteps, -vmax, vmax);
    return std::clamp(vp + sv.integral, -vmax, vmax);
  }
  void servo_plates(const Stresses& s) {
    const double A = kPi * s.radius * s.radius;
    // positive speed = towards the sample; too little stress => close in
    top_->velocity = Vec3(0, 0, -servo_speed(sv_top_, s3_ - s.top, A, s.k_top, 0.5 * s.height));
    bot_->velocity = Vec3(0, 0, servo_speed(sv_bot_, s3_ - s.bot, A, s.k_bot, 0.5 * s.height));
  }
  void servo_cylinder(const Stresses& s) {
    const double A = 2 * kPi * s.radius * s.height;
    cyl_->set_radial_velocity(-servo_speed(sv_lat_, s3_ - s.lateral, A, s.k_lat, s.radius));
  }
  void stop_walls() {
    top_->velocity.setZero();
    bot_->velocity.setZero();
    cyl_->set_radial_velocity(0);
    sv_top_.reset();
    sv_bot_.reset();
    sv_lat_.reset();
  }
  static constexpr double kServoIntegralSteps = 200;
  Servo sv_top_, sv_bot_, sv_lat_;

  // Scales every radius by f (masses and inertias follow); rebuilds the neighbour list when the
  // growth since the last build eats into the skin.
  void scale_radii(double f) {
    Particles& p = w_.particles();
    const double f3 = f * f * f;
    double rmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.radius[i] *= f;
      p.mass[i] *= f3;
      p.inertia[i] *= f3 * f * f;
      rmax = std::max(rmax, p.radius[i]);
    }
    scale_ *= f;
    if (w_.neighbors().builds() != built_at_) {
      built_at_ = w_.neighbors().builds();
      grown_since_build_ = 0;
    }
    grown_since_build_ += std::fabs(f - 1) * rmax;
    if (grown_since_build_ > 0.05 * w_.neighbors().skin()) {
      w_.neighbors().build(p);
      built_at_ = w_.neighbors().builds();
      grown_since_build_ = 0;
    }
  }

  void step() {
    w_.step();
    if (membrane_) {
      membrane_->z_bot = bot_->point().z();
      membrane_->z_top = top_->point().z();
    }
    if (progress_ && w_.time() >= next_progress_) {
      next_progress_ = w_.time() + c_.progress_interval;
      report(false);
    }
  }

  void report(bool force) {
    if (!progress_ && !force) return;
    if (!progress_) return;
    TriaxialProgress pr;
    pr.phase = phase_;
    pr.simulated_time = w_.initialised() ? w_.time() : 0;
    if (w_.initialised()) {
      const Stresses s = measure();
      pr.sigma_axial = s.axial;
      pr.sigma_lateral = s.lateral;
      pr.porosity = porosity(s);
    }
    pr.axial_strain = eps_a_;
    pr.deviatoric_stress = q_;
    pr.volumetric_strain = eps_v_;
    pr.fraction_done = fraction_;
    if (std::getenv("REGOLITH_TRIAXIAL_DEBUG") && w_.initialised()) {
      const Particles& p = w_.particles();
      double et = 0, er = 0, vmax = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        et += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        er += 0.5 * p.inertia[i] * p.w[i].squaredNorm();
        vmax = std::max(vmax, p.v[i].norm());
      }
      const Stresses s = measure();
      std::fprintf(stderr, "debug %s t=%.4f ke_ratio=%.3e trans=%.3e rot=%.3e vmax=%.3e top=%.1f bot=%.1f lat=%.1f "
                   "R=%.5f H=%.5f vtop=%.3e vbot=%.3e vR=%.3e ktop=%.3e klat=%.3e dt=%.3e touching=%zu\n",
                   phase_.c_str(), w_.time(), ke_ratio(), et, er, vmax, s.top, s.bot, s.lateral, s.radius, s.height,
                   top_->velocity.z(), bot_->velocity.z(), cyl_->radial_velocity(), s.k_top, s.k_lat, w_.dt(),
                   w_.touching_pairs());
    }
    progress_(pr);
  }

  // ------------------------------------------------------------------ phases
  // Frictionless growth towards the final radii: at full rate (expansion_time for the whole growth)
  // while the spheres are a gas, slowing down as contacts form (mean coordination towards 4) and as
  // the mean wall stress approaches the confining stress; it stops at the final radii or once the
  // packing carries the confining stress (jammed looser than the target).
  void expand() {
    phase_ = "expand";
    set_friction(0.0, 0.0);  // frictionless: no jamming looser than random close packing
    init_world();
    const double rate_max = std::log(1.0 / scale_) / c_.expansion_time;
    const double t0 = w_.time();
    while (scale_ < 1) {
      const Stresses s = measure();
      const double z = 2.0 * double(w_.touching_pairs()) / double(w_.particles().size());
      // jammed (a contact network, not the collisions of a gas, carries the stress): the compact
      // phase takes it from here
      if (s.mean >= s3_ && z >= 5) break;
      const double slow = std::clamp(1 - z / 4, 0.03, 1.0);
      const double f = std::min(1 + rate_max * slow * w_.dt(), 1.0 / scale_);
      scale_radii(f);
      step();
      if (w_.time() - t0 > c_.max_phase_time + c_.expansion_time) {
        res_.warnings.push_back("expand: stopped after " + number_text(w_.time() - t0) + " s at radius scale " + number_text(scale_));
        break;
      }
    }
    if (scale_ >= 1 - 1e-12) {  // the radii now hold the final distribution: set them exactly
      Particles& p = w_.particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double f = target_r_[p.id[i]] / p.radius[i];
        p.radius[i] *= f;
        p.mass[i] *= f * f * f;
        p.inertia[i] *= std::pow(f, 5);
      }
      scale_ = 1;
    }
    fraction_ = 0.1;
  }

  void compact() {
    phase_ = "compact";
    res_.prep_friction = c_.prep_friction >= 0 ? c_.prep_friction : c_.particle_particle.friction;
    set_friction(res_.prep_friction, c_.particle_particle.rolling_friction);
    init_world();
    const double t0 = w_.time();
    double stable_since = -1;
    while (true) {
      const Stresses s = measure();
      const double err = (s3_ - s.mean) / s3_;
      // shrinking only gently: a fast release unjams the packing, which then re-jams loose
      const double rate = c_.compact_strain_rate * std::clamp(err, -0.1, 1.0);
      scale_radii(1 + rate * w_.dt());
      step();
      const double t = w_.time() - t0;
      const bool ok = std::fabs(err) < 0.5 * c_.servo_tolerance && ke_ratio() < c_.equilibrium_ke_ratio;
      if (ok && stable_since < 0) stable_since = t;
      if (!ok) stable_since = -1;
      if (t >= c_.min_phase_time && stable_since >= 0 && t - stable_since >= 0.25 * c_.min_phase_time) break;
      if (t > c_.max_phase_time) {
        res_.warnings.push_back("compact: not in equilibrium after " + number_text(c_.max_phase_time) +
                                " s (mean stress error " + number_text(err) + ", kinetic energy ratio " + number_text(ke_ratio()) + ")");
        break;
      }
    }
    fraction_ = 0.25;
  }

  void consolidate() {
    phase_ = "consolidate";
    set_friction(c_.particle_particle.friction, c_.particle_particle.rolling_friction);
    w_.settings().gravity = Vec3(0, 0, -c_.gravity);
    init_world();
    const double t0 = w_.time();
    double stable_since = -1;
    const bool gravity_on = c_.gravity > 0;
    auto settle = [&](const char* what) {
      while (true) {
        const Stresses s = measure();
        servo_plates(s);
        // Under gravity the bottom plate is a fixed pedestal: it carries sigma3 plus the weight
        // (servoing both plates to sigma3 would let the sample sink for ever).
        if (gravity_on) bot_->velocity.setZero();
        servo_cylinder(s);
        step();
        const double t = w_.time() - t0;
        const double tol = c_.servo_tolerance * 0.5;
        const bool ok = std::fabs(s.top / s3_ - 1) < tol && (gravity_on || std::fabs(s.bot / s3_ - 1) < tol) &&
                        std::fabs(s.lateral / s3_ - 1) < tol && ke_ratio() < c_.equilibrium_ke_ratio;
        if (ok && stable_since < 0) stable_since = t;
        if (!ok) stable_since = -1;
        if (t >= c_.min_phase_time && stable_since >= 0 && t - stable_since >= 0.25 * c_.min_phase_time) break;
        if (t > c_.max_phase_time) {
          res_.warnings.push_back(std::string(what) + ": not in equilibrium after " + number_text(c_.max_phase_time) +
                                  " s (top " + number_text(s.top) + ", bottom " + number_text(s.bot) + ", lateral " + number_text(s.lateral) +
                                  " Pa, kinetic energy ratio " + number_text(ke_ratio()) + ")");
          break;
        }
      }
    };
    settle("consolidate");
    if (c_.bonded()) {
      bonds_ = std::make_shared<ParallelBondModel>(c_.bond);
      res_.bonds_created = bonds_->bond_pairs_within(w_);
      w_.add_force_hook(bonds_);
      const double t_keep = w_.time();
      init_world();  // the bonds may need a shorter time step
      w_.restore_clock(t_keep, w_.steps());
    }
    stop_walls();
    const Stresses s = measure();
    res_.porosity_consolidated = porosity(s);
    res_.porosity_core = core_porosity(s);
    if (std::fabs(res_.porosity_consolidated - c_.porosity) > 0.01)
      res_.warnings.push_back("porosity after consolidation " + number_text(res_.porosity_consolidated) + " differs from the target " +
                              number_text(c_.porosity) + " by more than 0.01 (a target denser than frictionless random close "
                              "packing is not reachable; a looser one needs a higher preparation.prep_friction)");
    fraction_ = 0.3;
  }

  void shear() {
    phase_ = "shear";
    if (c_.lateral == "pressure_membrane") {
      const Stresses s0 = measure();
      membrane_ = std::make_shared<PressureMembrane>(s3_, c_.membrane_cell * psd_.mean());
      membrane_->z_bot = bot_->point().z();
      membrane_->z_top = top_->point().z();
      cyl_->enabled = false;
      cyl_->set_radius(s0.radius * 1.5);  // out of the way
      w_.add_force_hook(membrane_);
      const double t_keep = w_.time();
      init_world();
      w_.restore_clock(t_keep, w_.steps());
    }
    Stresses s = measure();
    const double H0 = s.height, R0 = s.radius, V0 = kPi * R0 * R0 * H0;
    res_.height0 = H0;
    res_.diameter0 = 2 * R0;
    const double rate = c_.axial_strain_rate > 0 ? c_.axial_strain_rate
                                                 : c_.inertial_number / (d50_ * std::sqrt(c_.material.density / s3_));
    res_.axial_strain_rate = rate;
    res_.inertial_number = rate * d50_ * std::sqrt(c_.material.density / s3_);
    top_->velocity = Vec3(0, 0, -rate * H0);
    bot_->velocity.setZero();
    sv_lat_.integral = -0.5 * rate * R0;  // feed-forward: the radial rate of a sample at constant volume
    const double t0 = w_.time();
    const double z_top0 = top_->point().z();
    Particles& p = w_.particles();
    // state by id for the failure picture
    const std::size_t n = p.size();
    std::vector<Vec3> x0(n), rot(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) x0[p.id[i]] = p.x[i];
    double next = c_.output_strain_interval;
    double sa = 0, sr = 0, se = 0, ke = 0, co = 0;
    long cnt = 0;
    eps_a_ = 0;
    while (eps_a_ < c_.max_axial_strain) {
      if (!membrane_) servo_cylinder(s);
      step();
      const double dt = w_.dt();
      for (std::size_t i = 0; i < n; ++i) rot[p.id[i]] += dt * p.w[i];
      s = measure();
      eps_a_ = (z_top0 - top_->point().z()) / H0;
      sa += s.axial;
      sr += s.lateral;
      se += (s.lateral - s3_) / s3_;
      ++cnt;
      if (eps_a_ >= next || eps_a_ >= c_.max_axial_strain) {
        TriaxialPoint pt;
        pt.axial_strain = eps_a_;
        pt.sigma_axial = sa / double(cnt);
        pt.sigma_lateral = sr / double(cnt);
        pt.deviatoric_stress = pt.sigma_axial - pt.sigma_lateral;
        pt.servo_error = se / double(cnt);
        const double V = kPi * s.radius * s.radius * s.height;
        pt.volumetric_strain = (V0 - V) / V0;
        pt.time = w_.time() - t0;
        pt.coordination = 2.0 * double(w_.touching_pairs()) / double(n);
        pt.bonds_intact = bonds_ ? double(bonds_->intact()) : 0.0;
        pt.kinetic_energy = w_.kinetic_energy();
        res_.curve.push_back(pt);
        q_ = pt.deviatoric_stress;
        eps_v_ = pt.volumetric_strain;
        fraction_ = 0.3 + 0.7 * eps_a_ / c_.max_axial_strain;
        sa = sr = se = ke = co = 0;
        cnt = 0;
        next += c_.output_strain_interval;
      }
    }
    stop_walls();
    res_.snapshot.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      TriaxialParticleState& st = res_.snapshot[p.id[i]];
      st.id = p.id[i];
      st.radius = p.radius[i];
      for (int d = 0; d < 3; ++d) {
        st.x0[d] = x0[p.id[i]][d];
        st.x[d] = p.x[i][d];
      }
      st.rotation = rot[p.id[i]].norm();
    }
    phase_ = "done";
    fraction_ = 1;
  }

  void finish() {
    const auto& cv = res_.curve;
    if (cv.empty()) bad("shear", "no curve point recorded");
    // a blown-up run must stop with its reason, never hand back NaN peaks
    for (const auto& pt : cv)
      if (!std::isfinite(pt.deviatoric_stress) || !std::isfinite(pt.volumetric_strain) || !std::isfinite(pt.servo_error))
        bad("shear", "non-finite stress or strain at axial strain " + number_text(pt.axial_strain) +
                         " (the run became numerically unstable)");
    std::size_t ip = 0;
    for (std::size_t k = 1; k < cv.size(); ++k)
      if (cv[k].deviatoric_stress > cv[ip].deviatoric_stress) ip = k;
    res_.peak_deviatoric_stress = cv[ip].deviatoric_stress;
    res_.axial_strain_at_peak = cv[ip].axial_strain;
    const double from = cv.back().axial_strain - c_.residual_strain_window;
    double sum = 0;
    int m = 0;
    for (const auto& pt : cv)
      if (pt.axial_strain >= from - 1e-12) {
        sum += pt.deviatoric_stress;
        ++m;
      }
    res_.residual_deviatoric_stress = m ? sum / m : cv.back().deviatoric_stress;
    double e1 = 0, e2 = 0, emax = 0;
    for (const auto& pt : cv) {
      e1 += std::fabs(pt.servo_error);
      e2 += pt.servo_error * pt.servo_error;
      emax = std::max(emax, std::fabs(pt.servo_error));
    }
    res_.servo_error_mean = e1 / double(cv.size());
    res_.servo_error_rms = std::sqrt(e2 / double(cv.size()));
    res_.servo_error_max = emax;
    if (emax > c_.servo_tolerance)
      res_.warnings.push_back("servo: lateral stress off by up to " + number_text(100 * emax) + " % (tolerance " +
                              number_text(100 * c_.servo_tolerance) + " %)");
    if (res_.inertial_number > 1e-3)
      res_.warnings.push_back("inertial number " + number_text(res_.inertial_number) +
                              " above 1e-3: the test may not be quasi-static");
    if (bonds_) res_.bonds_broken = bonds_->broken();
    res_.ok = true;
  }

 public:
  void fill_clock() {
    res_.simulated_time = w_.initialised() ? w_.time() : 0;
    res_.steps = w_.initialised() ? w_.steps() : 0;
  }

 private:
  const TriaxialConfig& c_;
  TriaxialProgressFn progress_;
  TriaxialResult& res_;
  double s3_;
  World w_;
  PlaneWall *bot_ = nullptr, *top_ = nullptr;
  CylinderWall* cyl_ = nullptr;
  std::shared_ptr<ParallelBondModel> bonds_;
  std::shared_ptr<PressureMembrane> membrane_;
  SizeDistribution psd_;
  WallNormalLaw law_;
  std::vector<double> target_r_;
  double scale_ = 1, vsolid_ = 0, vmean_ = 0, d50_ = 0;
  std::uint64_t built_at_ = 0;
  double grown_since_build_ = 0;
  std::string phase_ = "fill";
  double next_progress_ = 0, fraction_ = 0, eps_a_ = 0, q_ = 0, eps_v_ = 0;
};

void fill_metrics(TriaxialResult& r) {
  auto& m = r.metrics;
  m["confining_stress_pa"] = r.confining_stress;
  m["peak_deviatoric_stress_pa"] = r.peak_deviatoric_stress;
  m["axial_strain_at_peak"] = r.axial_strain_at_peak;
  m["residual_deviatoric_stress_pa"] = r.residual_deviatoric_stress;
  m["axial_strain_rate_1_s"] = r.axial_strain_rate;
  m["inertial_number"] = r.inertial_number;
  m["porosity_target"] = r.porosity_target;
  m["porosity"] = r.porosity_consolidated;
  m["porosity_core"] = r.porosity_core;
  m["sample_height_m"] = r.height0;
  m["sample_diameter_m"] = r.diameter0;
  m["servo_error_mean"] = r.servo_error_mean;
  m["servo_error_max"] = r.servo_error_max;
  m["servo_error_rms"] = r.servo_error_rms;
  m["prep_friction"] = r.prep_friction;
  m["particles"] = double(r.particles);
  m["bonds_created"] = double(r.bonds_created);
  m["bonds_broken"] = double(r.bonds_broken);
  m["simulated_time_s"] = r.simulated_time;
  m["wall_time_s"] = r.wall_time;
  m["steps"] = double(r.steps);
  if (r.confining_stress > 0 && r.peak_deviatoric_stress > 0) {
    const double s1 = r.confining_stress + r.peak_deviatoric_stress;
    m["peak_friction_angle_deg"] = std::asin((s1 - r.confining_stress) / (s1 + r.confining_stress)) * 180 / kPi;
  }
}

}  // namespace

TriaxialResult run_triaxial(const TriaxialConfig& config, const TriaxialProgressFn& progress) {
  const auto t0 = Clock::now();
  TriaxialResult res;
  res.confining_stress = config.confining_stress;
  std::unique_ptr<Runner> runner;
  try {
    config.validate();
    runner = std::make_unique<Runner>(config, progress, res);
    runner->run();
  } catch (const SimulationError& e) {
    res.ok = false;
    res.error = std::string("simulation unstable: ") + e.what();
  } catch (const std::exception& e) {
    res.ok = false;
    res.error = e.what();
  }
  if (runner) {
    runner->fill_clock();
    runner->write_outputs();
  }
  res.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  fill_metrics(res);
  if (!config.output_dir.empty()) {
    try {
      write_triaxial_result_yaml(res, config.output_dir + "/result.yaml");
    } catch (const std::exception& e) {
      res.warnings.push_back(std::string("output: ") + e.what());
    }
  }
  return res;
}

// ============================================================================ files
namespace {
const std::vector<std::string>& curve_columns() {
  static const std::vector<std::string> c = {"axial_strain",   "deviatoric_stress_pa", "volumetric_strain",
                                             "sigma_axial_pa", "sigma_lateral_pa",     "servo_error",
                                             "time_s",         "coordination",         "bonds_intact",
                                             "kinetic_energy_j"};
  return c;
}
std::vector<double> point_row(const TriaxialPoint& p) {
  return {p.axial_strain, p.deviatoric_stress, p.volumetric_strain, p.sigma_axial,  p.sigma_lateral,
          p.servo_error,  p.time,              p.coordination,      p.bonds_intact, p.kinetic_energy};
}
TriaxialPoint row_point(const std::vector<double>& v) {
  TriaxialPoint p;
  p.axial_strain = v.at(0);
  p.deviatoric_stress = v.at(1);
  p.volumetric_strain = v.at(2);
  p.sigma_axial = v.at(3);
  p.sigma_lateral = v.at(4);
  p.servo_error = v.at(5);
  p.time = v.at(6);
  p.coordination = v.at(7);
  p.bonds_intact = v.at(8);
  p.kinetic_energy = v.at(9);
  return p;
}
}  // namespace

void write_triaxial_result_yaml(const TriaxialResult& r, const std::string& path) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "ok" << YAML::Value << r.ok;
  e << YAML::Key << "error" << YAML::Value << r.error;
  e << YAML::Key << "confining_stress" << YAML::Value << number_text(r.confining_stress);
  e << YAML::Key << "peak_deviatoric_stress" << YAML::Value << number_text(r.peak_deviatoric_stress);
  e << YAML::Key << "axial_strain_at_peak" << YAML::Value << number_text(r.axial_strain_at_peak);
  e << YAML::Key << "residual_deviatoric_stress" << YAML::Value << number_text(r.residual_deviatoric_stress);
  e << YAML::Key << "axial_strain_rate" << YAML::Value << number_text(r.axial_strain_rate);
  e << YAML::Key << "inertial_number" << YAML::Value << number_text(r.inertial_number);
  e << YAML::Key << "porosity_target" << YAML::Value << number_text(r.porosity_target);
  e << YAML::Key << "porosity_consolidated" << YAML::Value << number_text(r.porosity_consolidated);
  e << YAML::Key << "porosity_core" << YAML::Value << number_text(r.porosity_core);
  e << YAML::Key << "height0" << YAML::Value << number_text(r.height0);
  e << YAML::Key << "diameter0" << YAML::Value << number_text(r.diameter0);
  e << YAML::Key << "servo_error_mean" << YAML::Value << number_text(r.servo_error_mean);
  e << YAML::Key << "servo_error_max" << YAML::Value << number_text(r.servo_error_max);
  e << YAML::Key << "servo_error_rms" << YAML::Value << number_text(r.servo_error_rms);
  e << YAML::Key << "prep_friction" << YAML::Value << number_text(r.prep_friction);
  e << YAML::Key << "particles" << YAML::Value << r.particles;
  e << YAML::Key << "bonds_created" << YAML::Value << r.bonds_created;
  e << YAML::Key << "bonds_broken" << YAML::Value << r.bonds_broken;
  e << YAML::Key << "simulated_time" << YAML::Value << number_text(r.simulated_time);
  e << YAML::Key << "wall_time" << YAML::Value << number_text(r.wall_time);
  e << YAML::Key << "steps" << YAML::Value << r.steps;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : r.warnings) e << w;
  e << YAML::EndSeq;
  e << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : r.metrics) e << YAML::Key << k << YAML::Value << number_text(v);
  e << YAML::EndMap;
  e << YAML::Key << "curve_columns" << YAML::Value << YAML::Flow << curve_columns();
  e << YAML::Key << "curve" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : r.curve) {
    e << YAML::Flow << YAML::BeginSeq;
    for (double v : point_row(p)) e << number_text(v);
    e << YAML::EndSeq;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << e.c_str() << "\n";
}

TriaxialResult read_triaxial_result_yaml(const std::string& path) {
  TriaxialResult r;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    auto d = [&](const char* k, double& v) {
      if (n[k]) v = n[k].as<double>();
    };
    r.ok = n["ok"] && n["ok"].as<bool>();
    if (n["error"]) r.error = n["error"].as<std::string>();
    d("confining_stress", r.confining_stress);
    d("peak_deviatoric_stress", r.peak_deviatoric_stress);
    d("axial_strain_at_peak", r.axial_strain_at_peak);
    d("residual_deviatoric_stress", r.residual_deviatoric_stress);
    d("axial_strain_rate", r.axial_strain_rate);
    d("inertial_number", r.inertial_number);
    d("porosity_target", r.porosity_target);
    d("porosity_consolidated", r.porosity_consolidated);
    d("porosity_core", r.porosity_core);
    d("height0", r.height0);
    d("diameter0", r.diameter0);
    d("servo_error_mean", r.servo_error_mean);
    d("servo_error_max", r.servo_error_max);
    d("servo_error_rms", r.servo_error_rms);
    d("prep_friction", r.prep_friction);
    d("simulated_time", r.simulated_time);
    d("wall_time", r.wall_time);
    if (n["particles"]) r.particles = n["particles"].as<std::size_t>();
    if (n["bonds_created"]) r.bonds_created = n["bonds_created"].as<std::size_t>();
    if (n["bonds_broken"]) r.bonds_broken = n["bonds_broken"].as<std::size_t>();
    if (n["steps"]) r.steps = n["steps"].as<std::uint64_t>();
    if (n["warnings"])
      for (const auto& w : n["warnings"]) r.warnings.push_back(w.as<std::string>());
    if (n["metrics"])
      for (const auto& kv : n["metrics"]) r.metrics[kv.first.as<std::string>()] = kv.second.as<double>();
    if (n["curve"])
      for (const auto& row : n["curve"]) r.curve.push_back(row_point(row.as<std::vector<double>>()));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed triaxial result file: " + e.what());
  } catch (const std::out_of_range& e) {
    throw std::runtime_error(path + ": malformed triaxial result file: short curve row");
  }
  return r;
}

void write_triaxial_curve_csv(const TriaxialResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  const auto& cols = curve_columns();
  for (std::size_t k = 0; k < cols.size(); ++k) f << (k ? "," : "") << cols[k];
  f << "\n";
  f.precision(10);
  for (const auto& p : r.curve) {
    const auto row = point_row(p);
    for (std::size_t k = 0; k < row.size(); ++k) f << (k ? "," : "") << row[k];
    f << "\n";
  }
}

void write_triaxial_snapshot_csv(const TriaxialResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << "id,radius_m,x0_m,y0_m,z0_m,x_m,y_m,z_m,rotation_rad\n";
  f.precision(10);
  for (const auto& s : r.snapshot)
    f << s.id << "," << s.radius << "," << s.x0[0] << "," << s.x0[1] << "," << s.x0[2] << "," << s.x[0] << ","
      << s.x[1] << "," << s.x[2] << "," << s.rotation << "\n";
}

std::string format_triaxial_progress_line(const TriaxialProgress& p) {
  std::ostringstream s;
  s.precision(9);
  s << "PROGRESS phase=" << p.phase << " t=" << p.simulated_time << " eps=" << p.axial_strain
    << " q=" << p.deviatoric_stress << " ev=" << p.volumetric_strain << " sa=" << p.sigma_axial
    << " sr=" << p.sigma_lateral << " n=" << p.porosity << " fraction=" << p.fraction_done;
  return s.str();
}

bool parse_triaxial_progress_line(const std::string& line, TriaxialProgress& out) {
  if (line.rfind("PROGRESS ", 0) != 0) return false;
  std::istringstream in(line.substr(9));
  std::string tok;
  TriaxialProgress p;
  int seen = 0;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos) return false;
    const std::string k = tok.substr(0, eq), v = tok.substr(eq + 1);
    if (k == "phase") {
      p.phase = v;
      ++seen;
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || !end || *end) return false;
    if (k == "t") p.simulated_time = x;
    else if (k == "eps") p.axial_strain = x;
    else if (k == "q") p.deviatoric_stress = x;
    else if (k == "ev") p.volumetric_strain = x;
    else if (k == "sa") p.sigma_axial = x;
    else if (k == "sr") p.sigma_lateral = x;
    else if (k == "n") p.porosity = x;
    else if (k == "fraction") p.fraction_done = x;
    else return false;
    ++seen;
  }
  if (seen != 9) return false;
  out = p;
  return true;
}

std::string find_triaxial_tool(std::vector<std::string>* searched) {
  std::vector<std::string> cand;
  if (const char* b = std::getenv("REGOLITH_BIN_DIR"); b && *b) cand.push_back(std::string(b) + "/regolith_triaxial");
  const std::string exe = current_executable_path();
  if (!exe.empty()) {
    const std::string dir = fs::path(exe).parent_path().string();
    cand.push_back(dir + "/regolith_triaxial");
    cand.push_back(dir + "/devel/lib/regolith/regolith_triaxial");
    cand.push_back(dir + "/bin/regolith_triaxial");
  }
  if (searched) *searched = cand;
  for (const auto& c : cand)
    if (is_executable_file(c)) return c;
  return {};
}

std::vector<TriaxialResult> run_triaxial_batch(const std::vector<TriaxialConfig>& configs, int max_processes,
                                               const TriaxialBatchProgressFn& progress) {
  ToolBatchSpec spec;
  spec.tool_name = "regolith_triaxial";
  spec.tool = find_triaxial_tool(&spec.searched);
  spec.extra_args = {"--single"};
  spec.max_processes = max_processes;
  return run_tool_batch<TriaxialResult, TriaxialConfig, TriaxialProgress>(configs, spec, parse_triaxial_progress_line,
                                                                          progress, read_triaxial_result_yaml);
}

}  // namespace regolith
