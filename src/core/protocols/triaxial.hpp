#pragma once
// The drained triaxial compression test (seed 002) as a protocol object: configure -> run (drives
// a World through its phases) -> named metrics and curves.
//
// Phases:
//   fill         N spheres placed at random, without overlap, in the cell (radii scaled down by
//                preparation.initial_scale); N follows from the target porosity, the cell volume
//                and the size distribution (or is given).
//   expand       frictionless radius expansion to the target porosity of the cell (the radii
//                reach the size distribution exactly); stress-free as long as the target is looser
//                than frictionless jamming (random close packing).
//   compact      radius servo: all radii grow or shrink together until the mean wall stress equals
//                the confining stress, with the preparation friction (default: the test friction;
//                higher gives a looser sample). Homogeneous and isotropic, no wall moves.
//   consolidate  test friction, walls servo-controlled (plates: axial stress, cylinder radius:
//                lateral stress) to the confining stress until every stress is within tolerance and
//                the kinetic energy is low; gravity (if any) is switched on here; bonds (if any)
//                are created between touching pairs at the end of it.
//   shear        the top plate moves down at a constant axial strain rate (bottom fixed), the
//                lateral stress stays servo-controlled (rigid frictionless cylinder whose radius
//                follows, or a pressure membrane: the confining stress applied to the outermost
//                particles of each cell of an (angle, height) grid); the curves are recorded.
//
// Sign conventions (data/recordings/FORMAT.md): compression positive for stresses and axial
// strain; volumetric strain positive in contraction, negative in dilation. q = sigma_a - sigma_r.
// Stresses are those the boundaries measure: sigma_a = mean of the two plate forces / (pi R^2)
// (or the top plate's, confinement.axial_measurement),
// sigma_r = radial force on the cylinder / (2 pi R H) (or the applied membrane pressure).
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "world/parallel_bond.hpp"
#include "material/material.hpp"
#include "world/size_distribution.hpp"

namespace YAML {
class Node;
}

namespace regolith::campaign {
struct CampaignOptions;  // campaign/campaign.hpp
}

namespace regolith {

struct TriaxialConfig {
  TriaxialConfig();

  // --- sample (m); defaults: seed 002's 140 x 70 mm cell, its 1-1.5 mm spheres scaled x5
  double height = 0.14;
  double diameter = 0.07;
  double d_min = 5.0e-3, d_max = 7.5e-3;  // uniform on a number basis
  std::string size_distribution_yaml;     // a SizeDistribution map in YAML; overrides d_min/d_max
  double porosity = 0.38;                 // target porosity of the cell (1 - solid volume / cell volume)
  std::size_t particles = 0;              // 0 = from porosity, cell volume and size distribution
  // --- material and contact
  Material material;                      // grains
  Interaction particle_particle;
  Interaction platen, membrane;           // particle-plate, particle-cylinder (frictionless default)
  ContactModelSpec contact;               // contact.bond = parallel_bond creates bonds (below)
  ParallelBondParams bond;
  // --- confinement
  double confining_stress = 12500;        // Pa
  std::string lateral = "servo_cylinder"; // servo_cylinder | pressure_membrane
  double servo_gain = 0.2;                // fraction of the stress error a wall corrects per step
  double servo_max_strain_rate = 2.0;     // 1/s: fastest wall strain rate of the servo
  double servo_tolerance = 0.02;          // relative; consolidation ends within it, shear asserts it
  double gravity = 0;                     // m/s^2 along -z, on from consolidation
  double membrane_cell = 1.0;             // pressure_membrane: grid cell edge in mean diameters
  std::string axial_measurement = "mean"; // mean (of the two plates: mid-height with gravity) | top
                                          // (the load cell of a laboratory rig sits on the top cap)
  // --- preparation
  double prep_friction = -1;              // friction of the compact phase; < 0 = particle_particle.friction
  double initial_scale = 0.72;            // radii of the random fill / final radii
  double expansion_time = 0.04;           // s of the expand phase
  double compact_strain_rate = 0.5;       // 1/s: fastest radius growth rate of the compact phase
  double equilibrium_ke_ratio = 1e-6;     // a servo phase ends when the mean kinetic energy per
                                          // particle / (sigma3 x mean particle volume) is below this
  double min_phase_time = 0.01;           // s each servo phase lasts at least
  double max_phase_time = 0.4;            // s after which a servo phase ends with a warning
  // --- shearing
  double axial_strain_rate = 0;           // 1/s; 0 = from inertial_number
  double inertial_number = 1e-3;          // I = eps_dot d50 sqrt(rho / sigma3) when the rate is 0
  double max_axial_strain = 0.12;
  double output_strain_interval = 0.001;  // one curve point (stresses averaged over it) per this strain
  double residual_strain_window = 0.02;   // residual q: mean over the last this much axial strain
  // --- run control
  std::uint64_t seed = 1;
  int threads = 1;
  double time_step = 0;                   // s; 0 = time_step_safety x critical time step
  double time_step_safety = 0.25;
  double progress_interval = 0.01;        // s of simulated time between progress callbacks
  std::string output_dir;                 // empty = no files; else curve.csv, particles.csv, result.yaml

  static TriaxialConfig from_yaml(const YAML::Node& n, const std::string& file = "");
  static TriaxialConfig load(const std::string& path);
  std::string to_yaml() const;            // every field, in the layout from_yaml reads (exact round trip)
  // Named parameters for sweeps and calibration: friction, rolling_friction, restitution,
  // wall_friction (platen and membrane), youngs_modulus, poisson_ratio, density, porosity,
  // confining_stress, d_min, d_max, d_scale (multiplies both), particles, axial_strain_rate,
  // inertial_number, max_axial_strain, gravity, prep_friction, and bond_<ParallelBondParams name>
  // (bond_normal_strength, ...). Throws std::invalid_argument naming an unknown parameter or a bad value.
  void set_parameter(const std::string& name, double value);
  double get_parameter(const std::string& name) const;
  static std::vector<std::string> parameter_names();
  void validate() const;                  // std::invalid_argument naming the field
  // The sample's sizes: size_distribution_yaml when given, else uniform by number in
  // [d_min, d_max] (std::invalid_argument naming sample.size_distribution when it does not parse).
  SizeDistribution size_distribution() const;
  // The sample's sphere count: sample.particles, or (0) the count that fills the cell at the
  // configured porosity with spheres of psd's mean volume.
  std::size_t sample_spheres(const SizeDistribution& psd) const;
  bool bonded() const { return contact.bond == "parallel_bond"; }
};

struct TriaxialProgress {
  std::string phase;                      // fill, expand, compact, consolidate, shear, done
  double simulated_time = 0;
  double axial_strain = 0, deviatoric_stress = 0, volumetric_strain = 0;
  double sigma_axial = 0, sigma_lateral = 0, porosity = 0;
  double fraction_done = 0;
};

struct TriaxialPoint {
  double axial_strain = 0;       // compression positive
  double deviatoric_stress = 0;  // q = sigma_a - sigma_r (Pa), averaged over the interval
  double volumetric_strain = 0;  // contraction positive
  double sigma_axial = 0, sigma_lateral = 0;  // Pa, averaged over the interval
  double servo_error = 0;        // (sigma_r - sigma3) / sigma3, averaged over the interval
  double time = 0;               // s since the start of shearing
  double coordination = 0;       // mean touching contacts per particle
  double bonds_intact = 0;
  double kinetic_energy = 0;     // J
};

struct TriaxialParticleState {   // for the failure picture: positions at the start and end of shear
  std::uint64_t id = 0;
  double radius = 0;
  double x0[3] = {0, 0, 0}, x[3] = {0, 0, 0};
  double rotation = 0;           // |accumulated rotation vector| during shear (rad)
};

struct TriaxialResult {
  bool ok = false;
  std::string error;
  double confining_stress = 0;
  std::vector<TriaxialPoint> curve;
  double peak_deviatoric_stress = 0, axial_strain_at_peak = 0, residual_deviatoric_stress = 0;
  double axial_strain_rate = 0, inertial_number = 0;
  double porosity_target = 0, porosity_consolidated = 0;  // of the cell (solid volume / cell volume)
  double porosity_core = 0;  // of the core one largest diameter away from the boundaries
  double height0 = 0, diameter0 = 0;       // sample at the start of shearing (m)
  double servo_error_mean = 0, servo_error_max = 0, servo_error_rms = 0;  // |relative|, over the curve
  double prep_friction = 0;
  std::size_t particles = 0, bonds_created = 0, bonds_broken = 0;
  double simulated_time = 0, wall_time = 0;
  std::uint64_t steps = 0;
  std::vector<std::string> warnings;
  std::map<std::string, double> metrics;   // every scalar above by name (FORMAT.md names included)
  std::vector<TriaxialParticleState> snapshot;  // filled by run_triaxial; not in the result file
};

using TriaxialProgressFn = std::function<void(const TriaxialProgress&)>;

// One test. Never throws for a failed run: ok = false and error say why.
TriaxialResult run_triaxial(const TriaxialConfig& config, const TriaxialProgressFn& progress = {});

// Result file (YAML: scalars, warnings, metrics, the curve; not the snapshot) and CSV writers.
void write_triaxial_result_yaml(const TriaxialResult& r, const std::string& path);
TriaxialResult read_triaxial_result_yaml(const std::string& path);  // std::runtime_error naming the file
void write_triaxial_curve_csv(const TriaxialResult& r, const std::string& path);
void write_triaxial_snapshot_csv(const TriaxialResult& r, const std::string& path);
// One stdout line "PROGRESS phase=shear t=0.1 eps=0.01 q=1234 ev=-0.001 sa=... sr=... n=0.38 fraction=0.4"
std::string format_triaxial_progress_line(const TriaxialProgress& p);
bool parse_triaxial_progress_line(const std::string& line, TriaxialProgress& p);
std::string find_triaxial_tool(std::vector<std::string>* searched = nullptr);

// Several tests (e.g. one per confining stress) as separate processes of the regolith_triaxial
// tool, up to max_processes at once; results in config order.
using TriaxialBatchProgressFn = std::function<void(std::size_t run, const TriaxialProgress&)>;
std::vector<TriaxialResult> run_triaxial_batch(const std::vector<TriaxialConfig>& configs, int max_processes,
                                               const TriaxialBatchProgressFn& progress = {});
// The same batch as one campaign with the given back end (local processes or Slurm), folder,
// resume and retries (campaign/campaign.hpp); campaign.max_processes is the local back end's.
std::vector<TriaxialResult> run_triaxial_batch(const std::vector<TriaxialConfig>& configs,
                                               const campaign::CampaignOptions& campaign,
                                               const TriaxialBatchProgressFn& progress = {});
// The same configuration at several confining stresses.
std::vector<TriaxialConfig> triaxial_configs_for_stresses(const TriaxialConfig& base,
                                                          const std::vector<double>& confining_stresses);

}  // namespace regolith
