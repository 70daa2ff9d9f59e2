#pragma once
// Triaxial calibration campaign: named TriaxialConfig parameters calibrated so that the
// simulated peak deviatoric stresses reproduce the triaxial recordings of a recording set
// (data/recordings/FORMAT.md), e.g. qhe-triaxial (seed 002 Table 2).
//
//   recordings  every triaxial recording of the set with a measured peak_deviatoric_stress_pa is
//               one target; its conditions (confining_stress_pa, gravity_m_s2, porosity,
//               sample_height_m / sample_diameter_m x sample_scale, axial_strain_rate_1_s) are
//               applied to a copy of the base config. The measured numbers are always read from
//               the set, never built in.
//   design      factorial (levels per parameter) or Latin hypercube (runs points) over the box;
//               every design point is run at every recording's conditions with the same fill
//               seed (common random numbers: the response surface then sees the parameters, not
//               the packing's luck).
//   fit         per recording a polynomial response model of log(peak) (or of the peak) over
//               the design, in symmetric coded units: quadratic with interactions when the design
//               has enough points, else linear.
//   inverse     solve_inverse over all recordings at once: minimises sum_j (log q_j(x) - log
//               q_j,measured)^2 / log(1 + peak_tolerance)^2, i.e. the relative peak errors in units
//               of the tolerance (a 10 % error counts 1), inside the box.
//   confirm     the simulation re-run at the answer at every recording's conditions; the reported
//               simulated peaks, Mohr-Coulomb fit and max_peak_error are the confirmed ones.
//   files       output_dir: runs/<run>_<recording>/ per simulation, runs.csv, confirm_<recording>/,
//               calibrated_triaxial.yaml (TriaxialConfig::load); material_yaml (and
//               output_dir/material.yaml): the calibrated material in the keys of
//               calibration::read_material_yaml plus a bond: block and a calibration: block.
//
// ROS-free. The runner is injectable (TriaxialCalibrationOptions::runner) so that the pipeline can
// be tested with a cheap fake and so that a node can choose processes or threads.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calibration/inverse.hpp"
#include "campaign/campaign.hpp"
#include "calibration/parameter_space.hpp"
#include "protocols/triaxial.hpp"

namespace regolith::calibration {

// Runs a batch of triaxial tests and returns one result per config, in order. A failed run is
// TriaxialResult::ok == false; it must not throw for one bad run.
using TriaxialBatchRunner =
    std::function<std::vector<TriaxialResult>(const std::vector<TriaxialConfig>&, const TriaxialBatchProgressFn&)>;
// run_triaxial_batch: up to max_processes regolith_triaxial child processes (0 = number of CPUs).
TriaxialBatchRunner triaxial_process_runner(int max_processes);
// run_triaxial_batch as one campaign: campaign.backend local (campaign.max_processes processes)
// or slurm, in campaign.dir (resume, retries: campaign/campaign.hpp).
TriaxialBatchRunner triaxial_campaign_runner(const campaign::CampaignOptions& campaign);
// run_triaxial in this process, one config after the other.
TriaxialBatchRunner triaxial_in_process_runner();

struct TriaxialCalibrationOptions {
  std::vector<ParameterRange> parameters;   // TriaxialConfig::set_parameter names (e.g. friction, rolling_friction, bond_normal_strength)
  std::string design = "factorial";         // factorial | lhs
  int levels = 0, runs = 0; std::uint64_t design_seed = 1;  // factorial levels (0 = 3); LHS points (0 = 3 k + 3)
  TriaxialConfig base;
  std::string recording_set;                // folder or manifest.yaml; its triaxial recordings are the targets (confining stress, gravity, porosity, sample size applied)
  bool confirm = true;                      // re-run at the answer
  int max_processes = 0;                    // 0 = number of CPUs
  std::string output_dir, material_yaml;    // optional outputs
  // ---- added
  std::string model = "auto";               // auto | linear | quadratic (auto: quadratic when the design has
                                            // more points than terms + 1 and >= 3 levels, else linear)
  bool log_response = true;                 // model log(peak): relative errors become differences
  double peak_tolerance = 0.10;             // relative peak error that counts as reproduced
  double phi_tolerance_deg = 2.0;           // |simulated - measured| Mohr-Coulomb phi that counts as reproduced
  double sample_scale = 1.0;                // recording sample_height_m / sample_diameter_m x this (a smaller,
                                            // cheaper sample of the same H/D); 0 = keep the base's sample size
  std::string material_name;                // "" = base.material.name
  InverseOptions inverse;
  TriaxialBatchRunner runner;               // empty = triaxial_campaign_runner(campaign with max_processes)
  // Where the default runner runs the simulations: backend local | slurm, the Slurm settings, the
  // campaign folder, resume and retries (campaign/campaign.hpp). Its max_processes is ignored:
  // max_processes above is the local back end's.
  campaign::CampaignOptions campaign;

  // std::invalid_argument naming the field: design, parameters (empty; parameters[i] name empty,
  // unknown, repeated, a recording condition such as confining_stress, read by no chosen contact
  // sub-model; lo / hi not finite, lo >= hi, rejected by the config), levels, runs, model,
  // peak_tolerance, phi_tolerance_deg, sample_scale, max_processes, recording_set (empty or not
  // found), base, campaign.<field> (CampaignOptions::validate). Does not read the set.
  void validate() const;
};

struct TriaxialCalibrationProgress { std::string phase; std::size_t run = 0, runs = 0; double fraction_done = 0; std::string message; };

struct TriaxialCalibrationResult {
  bool ok = false; std::string message;
  std::vector<std::string> parameter_names; std::vector<double> best;   // calibrated values
  std::vector<double> confining_stresses, measured_peaks, simulated_peaks;  // Pa, per recording, at the answer (confirmed if confirm)
  double measured_phi_deg = 0, measured_c_pa = 0, simulated_phi_deg = 0, simulated_c_pa = 0;
  double max_peak_error = 0;                // max |sim/measured - 1|
  std::vector<std::string> warnings;
  // ---- added
  std::vector<std::string> recording_ids;   // per recording, set order
  std::vector<double> measured_strains_at_peak, measured_residuals;  // per recording (NaN: not recorded)
  std::vector<double> simulated_strains_at_peak, simulated_residuals; // of the confirmation runs (NaN without)
  std::vector<double> predicted_peaks;      // Pa, response models at the answer
  std::vector<double> peak_errors;          // sim/measured - 1 per recording (confirmed if confirm)
  bool confirmed = false;                   // every confirmation run succeeded
  bool within_tolerance = false;            // max_peak_error <= peak_tolerance
  bool phi_within_tolerance = false;        // |simulated_phi - measured_phi| <= phi_tolerance_deg
  bool has_mohr_coulomb = false;            // >= 2 distinct confining stresses: the four MC numbers are set
  std::vector<double> lower, upper;         // 1-tolerance uncertainty box of each parameter (solve_inverse)
  std::string design;                       // factorial | lhs
  std::size_t design_points = 0, simulations = 0, failed_runs = 0;
  std::string model_kind;                   // linear | quadratic
  std::vector<std::string> model_equations; // per recording
  std::vector<double> r_squared;            // per recording
  std::vector<std::vector<double>> points;  // design, one row per point (parameter order)
  std::vector<std::vector<double>> peaks;   // peaks[point][recording], Pa (NaN where the run failed)
  std::vector<TriaxialResult> confirmation; // per recording
  std::vector<double> inertial_numbers;     // of the confirmation runs (design runs when not confirmed)
  TriaxialConfig calibrated;                // base with the answer applied (recording conditions of the first)
  std::string material_yaml_path, runs_csv, config_yaml;  // written files ("" = none)
  std::string summary() const;              // a few lines for logs and service messages
};

using TriaxialCalibrationProgressFn = std::function<void(const TriaxialCalibrationProgress&)>;

// Throws std::invalid_argument for bad options (validate), for a recording set without a usable
// triaxial recording or whose conditions the config rejects, and RecordingError for a malformed
// set. Failed simulations do not throw: too few successful runs to fit a model give ok = false and
// a message naming the first failures.
TriaxialCalibrationResult calibrate_triaxial(const TriaxialCalibrationOptions&, const TriaxialCalibrationProgressFn& = {});

// The triaxial targets of a recording set and the base config at each one's conditions.
struct TriaxialTargets {
  std::vector<std::string> ids;
  std::vector<double> confining_stresses, measured_peaks;  // Pa
  std::vector<double> measured_strains_at_peak, measured_residuals;  // NaN where not recorded
  std::vector<TriaxialConfig> configs;                     // base at each recording's conditions
  std::string manifest;
  std::vector<std::string> warnings;
};
TriaxialTargets resolve_triaxial_targets(const TriaxialCalibrationOptions& options);

// The calibrated material (see the file comment). Throws std::runtime_error when it cannot be written.
void write_triaxial_material_yaml(const std::string& path, const TriaxialCalibrationResult& result,
                                  const TriaxialCalibrationOptions& options);

}  // namespace regolith::calibration
