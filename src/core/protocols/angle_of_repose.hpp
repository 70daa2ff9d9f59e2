#pragma once
// The angle-of-repose test as a protocol object: configure -> run (drives a World through its
// phases) -> named metrics. Methods: the ISO 4324 funnel of seed 001 (fill with the cap closed,
// settle, open the cap, let the pile form, stop on a kinetic-energy criterion), seed 000's variant
// with the funnel lifted to stay a few diameters above the pile tip, and the faster lifted
// cylinder. The angle is measured by protocols/aor_measure (Welsch M-estimator on many sections).
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "material/material.hpp"
#include "protocols/aor_measure.hpp"
#include "world/size_distribution.hpp"

namespace YAML {
class Node;
}

namespace regolith::campaign {
struct CampaignOptions;  // campaign/campaign.hpp
}

namespace regolith {

struct AorConfig {
  // Seed 001's set-up (Table 1 material, Table 2 interactions, Hertz + linear Coulomb + linear
  // spring rolling limit) at the scale of the defaults below; see config/protocols/aor.yaml.
  AorConfig();

  std::string method = "funnel";       // funnel | funnel_lifted | cylinder_lift
  // geometry (m); defaults: seed 001's ISO 4324 set-up scaled to run in minutes
  double funnel_outlet_diameter = 0.010;
  double funnel_top_diameter = 0.040;
  double funnel_cone_height = 0.030;
  double funnel_cylinder_height = 0.020;
  double funnel_height = 0.040;        // outlet above the plate
  double lift_gap_diameters = 4;       // funnel_lifted: outlet kept this many d50 above the tip
  double plate_diameter = 0.10;
  double cylinder_diameter = 0.030;    // cylinder_lift
  double cylinder_height = 0.060;
  double lift_speed = 0.05;            // m/s (cylinder_lift)
  // material and contact
  Material material;
  Interaction particle_particle, particle_wall;
  ContactModelSpec contact;
  std::string size_distribution_yaml;  // a SizeDistribution in YAML; empty = monodisperse d50
  double d50 = 1.5e-3;
  std::string shape = "sphere";        // sphere | path of a clump template / shape-class mix YAML
  std::size_t particles = 3000;
  double gravity = 9.81;               // m/s^2, magnitude (-z)
  // run control
  std::uint64_t seed = 1;
  int threads = 1;
  double time_step = 0;                // 0 = automatic
  double time_step_safety = 0.2;       // automatic step = this x critical time step
  double settle_ke_per_particle = 1e-9;  // J: fill/settle phase ends below this
  double stop_ke_per_particle = 1e-9;    // J: the pile is at rest below this
  double max_time = 10;                // s of simulated time, then stop with a warning
  // --- additions (helper): material of the rigid parts, fill and phase control
  Material wall_material;              // plate, funnel, cap, cylinder (steel by default)
  std::string fill_method = "lattice"; // lattice (bottom-up, fast to settle) | random | auto
  double fill_max_volume_fraction = 0.5;  // container extended upward when the fill would exceed it
  double min_settle_time = 0.05;       // s: the settle phase lasts at least this long
  double stall_time = 0.2;             // s without any discharge => the outlet is blocked, flow over
  double check_interval = 0.002;       // s between kinetic-energy / lost-particle checks
  double progress_interval = 0.01;     // s of simulated time between progress callbacks
  AorMeasureOptions measure;           // sections, crop (10 d50), Welsch constant
  std::string output_dir;              // empty = no files; else CSV, PNG, VTK frames
  double vtk_interval = 0;             // s between VTK frames (0 = final only)

  static AorConfig from_yaml(const YAML::Node& n, const std::string& file);
  static AorConfig load(const std::string& path);  // from_yaml of a file (errors name the file)
  // Every field as YAML in the layout from_yaml reads (numbers as the shortest text that reads
  // back exactly: an exact round trip).
  std::string to_yaml() const;
  // Sets a named physical parameter: friction, rolling_friction, restitution,
  // tangential_stiffness_ratio, surface_energy, adhesive_distance, adhesive_force_fraction
  // (particle-particle), the same with prefix wall_ (particle-wall), youngs_modulus,
  // poisson_ratio, density, gravity, d50, particles. Throws std::invalid_argument naming it.
  void set_parameter(const std::string& name, double value);
  static std::vector<std::string> parameter_names();
  void validate() const;               // std::invalid_argument naming the field
  // The particles' sizes: size_distribution_yaml when given, else all of diameter d50
  // (std::invalid_argument naming particles.size_distribution when it does not parse).
  SizeDistribution size_distribution() const;
  // The clump template file `shape` names (relative paths also against the source tree).
  std::string shape_path() const;
  double get_parameter(const std::string& name) const;  // same names as set_parameter
};

struct AorProgress {
  std::string phase;                   // fill, settle, discharge, rest, measure
  double simulated_time = 0;
  double kinetic_energy = 0;
  std::size_t particles = 0, settled = 0;
  double fraction_done = 0;            // rough, for a progress bar
};

struct AorResult {
  bool ok = false;
  std::string error;                   // why it failed (SimulationError, bad config)
  AorMeasurement measurement;          // angle mean/std, sections, profile, warnings
  double angle_deg = 0, angle_std_deg = 0;
  std::size_t particles = 0;
  double simulated_time = 0, wall_time = 0;
  std::vector<std::string> warnings;
  std::map<std::string, double> metrics;  // every named metric (angle_of_repose_deg, ...)
  std::uint64_t steps = 0;             // addition: integration steps taken
};

// --- additions (helper): the machine-readable side of the regolith_aor tool.
// Result file: YAML with ok, error, angle_deg, ..., warnings, metrics and the measurement
// (everything except the representative-section points, which the section CSV holds).
void write_aor_result_yaml(const AorResult& r, const std::string& path);
AorResult read_aor_result_yaml(const std::string& path);  // std::runtime_error naming the file
// One stdout line: "PROGRESS phase=discharge t=0.125 ke=1.2e-05 particles=3000 settled=12
// fraction=0.41" (no newline); parse_aor_progress_line accepts exactly that and returns false
// for any other line.
std::string format_aor_progress_line(const AorProgress& p);
bool parse_aor_progress_line(const std::string& line, AorProgress& p);
// The regolith_aor executable: $REGOLITH_BIN_DIR, then beside /proc/self/exe, then
// <that dir>/devel/lib/regolith and <that dir>/bin. Empty when none is executable; `searched`
// receives the places looked at.
std::string find_aor_tool(std::vector<std::string>* searched = nullptr);

using AorProgressFn = std::function<void(const AorProgress&)>;

AorResult run_angle_of_repose(const AorConfig& config, const AorProgressFn& progress = {});

// Runs several tests as separate processes (one per core, up to max_processes) through the
// regolith_aor tool; progress lines of every child are forwarded with its index.
using AorBatchProgressFn = std::function<void(std::size_t run, const AorProgress&)>;
std::vector<AorResult> run_angle_of_repose_batch(const std::vector<AorConfig>& configs,
                                                 int max_processes,
                                                 const AorBatchProgressFn& progress = {});
// The same batch as one campaign with the given back end (local processes or Slurm), folder,
// resume and retries (campaign/campaign.hpp); campaign.max_processes is the local back end's.
std::vector<AorResult> run_angle_of_repose_batch(const std::vector<AorConfig>& configs,
                                                 const campaign::CampaignOptions& campaign,
                                                 const AorBatchProgressFn& progress = {});

}  // namespace regolith
