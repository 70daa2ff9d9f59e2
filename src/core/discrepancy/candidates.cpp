// The candidate library: one entry per mechanism (see candidates.hpp).
#include "discrepancy/candidates.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

constexpr double kPiLocal = 3.14159265358979323846;

std::string num(double v, int digits = 3) { return number_text(v, digits); }

// A contact force scale of the recordings: the lowest confining stress over one grain's cross
// section. The adhesion and bond ranges reach forces of that order at their top, so that the
// top of a range is a strong effect at the lowest stress and a weak one at the highest.
double force_scale(const CandidateContext& c) { return c.min_confining_stress * c.d50 * c.d50; }

bool is_linear_normal(const TriaxialConfig& c) { return c.contact.normal != "hertz"; }

// The angle of repose's force scale: the weight of a d50 grain at the lowest gravity of the
// recordings. The adhesion range reaches 10 x that weight at its top (a granular Bond number of
// 10 at the most cohesive condition: a strongly cohesive pile), so that the mechanism's signature
// falls with gravity and grain size as the Bond number does.
double aor_weight(const CandidateContext& c) { return c.density * kPiLocal / 6 * std::pow(c.d50, 3) * c.gravity; }
constexpr double kAorMaxBond = 10;

std::vector<Candidate> make_library() {
  std::vector<Candidate> lib;
  {
    Candidate a;
    a.name = "adhesion";
    a.physics = "contact adhesion (van der Waals / electrostatic cohesion between grains)";
    a.parameter = "surface_energy (J/m^2) with the Hertz normal law (JKR); adhesive_force_fraction (-) with linear laws";
    a.switch_on = "contact.adhesion = jkr, particle_particle.surface_energy = p (Hertz normal law); "
                  "else contact.adhesion = weight_fraction, adhesive_force_fraction = p, adhesive_distance = 0.05 d50";
    a.screening_fraction = 0.3;
    a.range = [](const TriaxialConfig& b, const CandidateContext& c) {
      if (is_linear_normal(b)) {
        // f_adh x the lighter grain's weight at 9.81 m/s^2 (seed 001's weight-fraction law)
        const double weight = c.density * kPiLocal / 6 * std::pow(c.d50, 3) * 9.81;
        return CandidateRange{0, std::max(1.0, force_scale(c) / weight)};
      }
      // JKR pull-off 1.5 pi (2 gamma) R*, R* = d50 / 4: gamma_max gives the force scale
      return CandidateRange{0, force_scale(c) / (1.5 * kPiLocal * 2 * 0.25 * c.d50)};
    };
    a.off_value = [](const TriaxialConfig&) { return 0.0; };
    a.unavailable = [](const TriaxialConfig& b) -> std::string {
      if (b.contact.adhesion != "none") return "the baseline already has adhesion (" + b.contact.adhesion + ")";
      return "";
    };
    a.apply_triaxial = [](TriaxialConfig& c, double p) {
      if (p <= 0) return;
      if (is_linear_normal(c)) {
        c.contact.adhesion = "weight_fraction";
        c.particle_particle.adhesive_force_fraction = p;
        c.particle_particle.adhesive_distance = 0.05 * c.size_distribution().d50();
      } else {
        c.contact.adhesion = "jkr";
        c.particle_particle.surface_energy = p;
      }
    };
    a.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) {
      m["contact"]["adhesion"] = f.contact.adhesion;
      m["particle_particle"]["surface_energy"] = number_text(f.particle_particle.surface_energy);
      m["particle_particle"]["adhesive_force_fraction"] = number_text(f.particle_particle.adhesive_force_fraction);
      m["particle_particle"]["adhesive_distance"] = number_text(f.particle_particle.adhesive_distance);
    };
    a.describe = [](double p) { return "adhesion strength " + num(p) + " (surface energy J/m^2 for JKR)"; };
    a.aor_range = [](const AorConfig& b, const CandidateContext& c) {
      if (b.contact.normal != "hertz") return CandidateRange{0, std::max(1.0, kAorMaxBond * c.gravity / 9.81)};
      return CandidateRange{0, kAorMaxBond * aor_weight(c) / (1.5 * kPiLocal * 2 * 0.25 * c.d50)};
    };
    a.aor_off_value = [](const AorConfig&) { return 0.0; };
    a.aor_unavailable = [](const AorConfig& b) -> std::string {
      if (b.contact.adhesion != "none") return "the baseline already has adhesion (" + b.contact.adhesion + ")";
      return "";
    };
    a.apply_aor = [](AorConfig& c, double p) {
      if (p <= 0) return;
      if (c.contact.normal != "hertz") {
        c.contact.adhesion = "weight_fraction";
        c.particle_particle.adhesive_force_fraction = p;
        c.particle_particle.adhesive_distance = 0.05 * c.size_distribution().d50();
      } else {
        c.contact.adhesion = "jkr";
        c.particle_particle.surface_energy = p;
      }
    };
    lib.push_back(a);
  }
  {
    Candidate r;
    r.name = "rolling_resistance";
    r.physics = "rolling resistance (the usual stand-in for grain shape and surface roughness)";
    r.parameter = "rolling_friction (-), EPSD2 law (triaxial), linear spring with limit (angle of repose)";
    r.switch_on = "contact.rolling = epsd2, particle_particle.rolling_friction = p";
    r.screening_fraction = 0.4;
    r.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0, 0.6}; };
    r.off_value = [](const TriaxialConfig& b) { return b.contact.rolling == "none" ? 0.0 : b.particle_particle.rolling_friction; };
    r.unavailable = [](const TriaxialConfig& b) -> std::string {
      if (b.contact.rolling != "none") return "the baseline already has rolling resistance (" + b.contact.rolling + ")";
      return "";
    };
    r.apply_triaxial = [](TriaxialConfig& c, double p) {
      if (p <= 0) return;
      c.contact.rolling = "epsd2";
      c.particle_particle.rolling_friction = p;
    };
    r.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) {
      m["contact"]["rolling"] = f.contact.rolling;
      m["particle_particle"]["rolling_friction"] = number_text(f.particle_particle.rolling_friction);
    };
    r.describe = [](double p) { return "rolling friction " + num(p); };
    r.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 0.6}; };
    r.aor_off_value = [](const AorConfig& b) { return b.contact.rolling == "none" ? 0.0 : b.particle_particle.rolling_friction; };
    // A rolling law at zero rolling friction (the AoR protocol's default composition) is no
    // rolling resistance: the mechanism can still be switched on by its coefficient.
    r.aor_unavailable = [](const AorConfig& b) -> std::string {
      if (b.contact.rolling != "none" && b.particle_particle.rolling_friction > 0)
        return "the baseline already has rolling resistance (" + b.contact.rolling + ", rolling friction " +
               num(b.particle_particle.rolling_friction) + ")";
      return "";
    };
    // the AoR protocol's rolling law (seed 001: linear spring with a Coulomb-like limit)
    r.apply_aor = [](AorConfig& c, double p) {
      if (p <= 0) return;
      if (c.contact.rolling == "none") c.contact.rolling = "linear_spring_limit";
      c.particle_particle.rolling_friction = p;
    };
    lib.push_back(r);
  }
  {
    Candidate b;
    b.name = "cementation";
    b.physics = "cementation: parallel bonds between touching grains, formed at consolidation (seed 002)";
    b.parameter = "bond strength (Pa), normal = shear strength";
    b.switch_on = "contact.bond = parallel_bond, bond.normal_strength = bond.shear_strength = p";
    b.screening_fraction = 0.3;
    b.range = [](const TriaxialConfig&, const CandidateContext& c) {
      // bond area pi (d50/2)^2: the top strength carries the force scale
      return CandidateRange{0, 4 * force_scale(c) / (kPiLocal * c.d50 * c.d50)};
    };
    b.off_value = [](const TriaxialConfig&) { return 0.0; };
    b.unavailable = [](const TriaxialConfig& c) -> std::string {
      return c.bonded() ? "the baseline already has parallel bonds" : "";
    };
    b.apply_triaxial = [](TriaxialConfig& c, double p) {
      if (p <= 0) return;
      c.contact.bond = "parallel_bond";
      c.bond.normal_strength = p;
      c.bond.shear_strength = p;
    };
    b.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) {
      m["contact"]["bond"] = f.contact.bond;
      m["bond"] = YAML::Load(f.bond.to_yaml());
    };
    b.describe = [](double p) { return "bond strength " + num(p / 1e3) + " kPa"; };
    b.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 1}; };
    b.aor_off_value = [](const AorConfig&) { return 0.0; };
    b.aor_unavailable = [](const AorConfig&) -> std::string {
      return "the angle-of-repose protocol forms no bonds (the pile is poured, not consolidated)";
    };
    b.apply_aor = [](AorConfig&, double) {};
    lib.push_back(b);
  }
  {
    Candidate k;
    k.name = "clumps";
    k.physics = "non-spherical grains (multi-sphere clump templates)";
    k.parameter = "clump template (discrete)";
    k.switch_on = "AorConfig::shape = a clump template (config/clumps/); the triaxial protocol fills spheres only";
    k.discrete = true;
    k.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0, 1}; };
    k.off_value = [](const TriaxialConfig&) { return 0.0; };
    k.unavailable = [](const TriaxialConfig&) -> std::string {
      return "the triaxial protocol fills spheres only (clumps exist in the angle-of-repose protocol)";
    };
    k.apply_triaxial = [](TriaxialConfig&, double) {};
    k.patch_material = [](YAML::Node&, const TriaxialConfig&, double) {};
    k.describe = [](double) { return std::string("clumps"); };
    k.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 1}; };
    k.aor_off_value = [](const AorConfig&) { return 0.0; };
    k.aor_unavailable = [](const AorConfig& b) -> std::string {
      return b.shape == "sphere" ? "" : "the baseline's grains are already clumps (" + b.shape + ")";
    };
    // FJS-1's general clump template (config/clumps/), scaled to the equivalent diameter d50
    k.apply_aor = [](AorConfig& c, double p) {
      if (p >= 0.5) c.shape = "config/clumps/fjs1_general.yaml";
    };
    lib.push_back(k);
  }
  {
    Candidate s;
    s.name = "size_distribution";
    s.physics = "a wider grain size distribution at the same mean diameter";
    s.parameter = "relative half-width w = (d_max - d_min) / (d_max + d_min) of a uniform distribution (-)";
    s.switch_on = "sample.d_min = d (1 - w), sample.d_max = d (1 + w), d the baseline's mean of d_min and d_max";
    s.screening_fraction = 1.0;
    s.range = [](const TriaxialConfig& b, const CandidateContext&) {
      const double w0 = (b.d_max - b.d_min) / (b.d_max + b.d_min);
      return CandidateRange{w0, std::max(w0 + 0.05, 0.45)};
    };
    s.off_value = [](const TriaxialConfig& b) { return (b.d_max - b.d_min) / (b.d_max + b.d_min); };
    s.unavailable = [](const TriaxialConfig& b) -> std::string {
      return b.size_distribution_yaml.empty() ? "" : "the baseline's size distribution is given as a map (sample.size_distribution)";
    };
    s.apply_triaxial = [](TriaxialConfig& c, double w) {
      const double d = 0.5 * (c.d_min + c.d_max);
      c.d_min = d * (1 - w);
      c.d_max = d * (1 + w);
    };
    s.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) {
      YAML::Node psd;
      psd["type"] = "uniform";
      psd["min"] = number_text(f.d_min);
      psd["max"] = number_text(f.d_max);
      m["particles"]["size_distribution"] = psd;
    };
    s.describe = [](double w) { return "size half-width w = " + num(w); };
    s.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 0.45}; };
    s.aor_off_value = [](const AorConfig&) { return 0.0; };  // monodisperse d50
    s.aor_unavailable = [](const AorConfig& b) -> std::string {
      return b.size_distribution_yaml.empty() ? "" : "the baseline already has a size distribution (particles.size_distribution)";
    };
    s.apply_aor = [](AorConfig& c, double w) {
      if (w <= 0) return;
      c.size_distribution_yaml = "{type: uniform, units: m, min: " + number_text(c.d50 * (1 - w)) + ", max: " +
                                 number_text(c.d50 * (1 + w)) + "}";
    };
    lib.push_back(s);
  }
  {
    Candidate w;
    w.name = "boundary_friction";
    w.physics = "friction between the grains and the loading plates / lateral boundary";
    w.parameter = "wall_friction (-)";
    w.switch_on = "platen.friction = membrane.friction = p (TriaxialConfig wall_friction)";
    w.screening_fraction = 0.5;
    w.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0, 0.6}; };
    w.off_value = [](const TriaxialConfig& b) { return b.platen.friction; };
    w.unavailable = [](const TriaxialConfig& b) -> std::string {
      return b.platen.friction > 0.3 ? "the baseline's boundaries already have friction " + num(b.platen.friction) : "";
    };
    w.apply_triaxial = [](TriaxialConfig& c, double p) { c.set_parameter("wall_friction", p); };
    w.patch_material = [](YAML::Node& m, const TriaxialConfig&, double p) { m["particle_wall"]["friction"] = number_text(p); };
    w.describe = [](double p) { return "boundary friction " + num(p); };
    w.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 0.6}; };
    w.aor_off_value = [](const AorConfig& b) { return b.particle_wall.friction; };
    w.aor_unavailable = [](const AorConfig& b) -> std::string {
      return b.particle_wall.friction > 0.3 ? "the baseline's plate and walls already have friction " + num(b.particle_wall.friction)
                                            : "";
    };
    w.apply_aor = [](AorConfig& c, double p) { c.set_parameter("wall_friction", p); };
    lib.push_back(w);
  }
  {
    Candidate l;
    l.name = "stiffness_law";
    l.physics = "the contact stiffness law: Hertzian (stiffness grows with the force) vs linear (constant)";
    l.parameter = "switch (0 = the baseline's law, 1 = the other law)";
    l.switch_on = "contact.normal = linear_dashpot when the baseline is hertz, else hertz";
    l.discrete = true;
    l.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0, 1}; };
    l.off_value = [](const TriaxialConfig&) { return 0.0; };
    l.unavailable = [](const TriaxialConfig& b) -> std::string {
      if (b.contact.adhesion == "jkr") return "JKR adhesion needs the Hertz law";
      if (b.contact.tangential == "mindlin_deresiewicz") return "Mindlin-Deresiewicz needs the Hertz law";
      return "";
    };
    l.apply_triaxial = [](TriaxialConfig& c, double p) {
      if (p < 0.5) return;
      c.contact.normal = c.contact.normal == "hertz" ? "linear_dashpot" : "hertz";
    };
    l.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) { m["contact"]["normal"] = f.contact.normal; };
    l.describe = [](double p) { return std::string(p >= 0.5 ? "the other stiffness law" : "the baseline's law"); };
    l.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0, 1}; };
    l.aor_off_value = [](const AorConfig&) { return 0.0; };
    l.aor_unavailable = [](const AorConfig& b) -> std::string {
      if (b.contact.adhesion == "jkr") return "JKR adhesion needs the Hertz law";
      if (b.contact.tangential == "mindlin_deresiewicz") return "Mindlin-Deresiewicz needs the Hertz law";
      return "";
    };
    l.apply_aor = [](AorConfig& c, double p) {
      if (p < 0.5) return;
      c.contact.normal = c.contact.normal == "hertz" ? "linear_dashpot" : "hertz";
    };
    lib.push_back(l);
  }
  {
    Candidate e;
    e.name = "stiffness";
    e.physics = "grain stiffness (Young's modulus of the contact law)";
    e.parameter = "factor on the baseline's youngs_modulus (-)";
    e.switch_on = "material.youngs_modulus = p x the baseline's";
    e.one_sided = false;
    e.screening_fraction = 0.25;  // off 1 -> 1.75
    e.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0.25, 4.0}; };
    e.off_value = [](const TriaxialConfig&) { return 1.0; };
    e.unavailable = [](const TriaxialConfig&) -> std::string { return ""; };
    e.apply_triaxial = [](TriaxialConfig& c, double p) { c.material.youngs_modulus *= p; };
    e.patch_material = [](YAML::Node& m, const TriaxialConfig& f, double) {
      m["material"]["youngs_modulus"] = number_text(f.material.youngs_modulus);
    };
    e.describe = [](double p) { return "Young's modulus x " + num(p); };
    e.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0.25, 4.0}; };
    e.aor_off_value = [](const AorConfig&) { return 1.0; };
    e.aor_unavailable = [](const AorConfig&) -> std::string { return ""; };
    e.apply_aor = [](AorConfig& c, double p) { c.material.youngs_modulus *= p; };
    lib.push_back(e);
  }
  {
    Candidate d;
    d.name = "damping";
    d.physics = "contact damping (normal restitution)";
    d.parameter = "restitution (-)";
    d.switch_on = "particle_particle.restitution = p";
    d.one_sided = false;
    d.screening_fraction = 0.7;
    d.range = [](const TriaxialConfig&, const CandidateContext&) { return CandidateRange{0.1, 0.95}; };
    d.off_value = [](const TriaxialConfig& b) { return b.particle_particle.restitution; };
    d.unavailable = [](const TriaxialConfig&) -> std::string { return ""; };
    d.apply_triaxial = [](TriaxialConfig& c, double p) { c.particle_particle.restitution = p; };
    d.patch_material = [](YAML::Node& m, const TriaxialConfig&, double p) { m["particle_particle"]["restitution"] = number_text(p); };
    d.describe = [](double p) { return "restitution " + num(p); };
    d.aor_range = [](const AorConfig&, const CandidateContext&) { return CandidateRange{0.1, 0.95}; };
    d.aor_off_value = [](const AorConfig& b) { return b.particle_particle.restitution; };
    d.aor_unavailable = [](const AorConfig&) -> std::string { return ""; };
    d.apply_aor = [](AorConfig& c, double p) { c.particle_particle.restitution = p; };
    lib.push_back(d);
  }
  return lib;
}

}  // namespace

const std::vector<Candidate>& candidate_library() {
  static const std::vector<Candidate> lib = make_library();
  return lib;
}

const Candidate* find_candidate(const std::string& name) {
  for (const Candidate& c : candidate_library())
    if (c.name == name) return &c;
  return nullptr;
}

std::string candidate_names() {
  std::string s;
  for (const Candidate& c : candidate_library()) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

}  // namespace regolith::discrepancy
