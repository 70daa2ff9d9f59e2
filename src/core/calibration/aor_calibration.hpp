#pragma once
// Angle-of-repose calibration campaign, end to end:
//
//   design (factorial | Morris | LHS) over named AorConfig parameters
//     -> one AorConfig per design point (AorConfig::set_parameter on a copy of the base)
//     -> batch of simulations (injected runner; the default is run_angle_of_repose_batch)
//     -> response model: MLR on intercept + linear terms in physical units for a factorial
//        (seed 000 eq. 2), stepwise regression in [0,1] coded units for Morris / LHS (seed 001
//        eq. 25); R^2 and the rest of the fit statistics
//     -> inverse problem to a target angle or to the angle_of_repose recording of a recording set
//        (its gravity_m_s2 and optional method / geometry conditions are applied to the runs),
//        with the 1-std uncertainty box of solve_inverse
//     -> confirmation: the simulation re-run at the answer
//     -> material YAML (write_material_yaml) that other nodes load with read_material_yaml.
//
// ROS-free. The runner is a parameter so that the pipeline logic can be tested with a fake
// (a function of the parameters) and so that the ROS node can choose processes or threads.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "calibration/design.hpp"
#include "campaign/campaign.hpp"
#include "calibration/inverse.hpp"
#include "calibration/morris.hpp"
#include "calibration/parameter_space.hpp"
#include "calibration/response_model.hpp"
#include "calibration/stepwise.hpp"
#include "protocols/angle_of_repose.hpp"

namespace regolith::calibration {

// Runs a batch of AoR tests and returns one result per config, in order. A failed run is
// reported by AorResult::ok == false (it must not throw for one bad run).
using AorBatchRunner =
    std::function<std::vector<AorResult>(const std::vector<AorConfig>&, const AorBatchProgressFn&)>;

// run_angle_of_repose_batch with up to max_processes child processes (the regolith_aor tool).
AorBatchRunner process_batch_runner(int max_processes);
// run_angle_of_repose_batch as one campaign: campaign.backend local (campaign.max_processes
// processes) or slurm, in campaign.dir (resume, retries: campaign/campaign.hpp).
AorBatchRunner campaign_batch_runner(const campaign::CampaignOptions& campaign);
// run_angle_of_repose in this process, one config after the other.
AorBatchRunner in_process_runner();

struct AorCalibrationOptions {
  // ---- design
  std::string design = "factorial";      // factorial | morris | lhs
  std::vector<ParameterRange> parameters;  // names as AorConfig::set_parameter takes them
  int levels = 0;                          // factorial levels (0 = 3) / Morris grid levels (0 = 6)
  int runs = 0;                            // LHS points (0 = 9) / Morris trajectories (0 = 7)
  std::uint64_t design_seed = 1;           // Morris / LHS
  // ---- response model
  // auto: linear for factorial, stepwise for morris / lhs. linear: intercept + x_i (physical
  // units, seed 000 eq. 2). quadratic: full second order (symmetric coding). stepwise: seed 001.
  std::string model = "auto";
  StepwiseOptions stepwise = default_stepwise();
  InverseOptions inverse;
  // ---- target: the recording set wins when given
  double target_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double target_std_deg = std::numeric_limits<double>::quiet_NaN();
  std::string recording_set;   // folder or manifest.yaml (data/recordings/FORMAT.md)
  std::string recording_id;    // which angle_of_repose recording (empty = the first one)
  // gravity_m_s2 of the recording is always applied; with this on, also method and the optional
  // geometry conditions (particle_diameter_m, funnel_outlet_diameter_m, funnel_height_m,
  // plate_diameter_m).
  bool apply_recording_conditions = true;
  bool keep_base_method = false;  // true: base.method wins over the recording's method (warned)
  // ---- simulations
  AorConfig base;              // every run starts from it
  bool confirm = true;         // re-run the simulation at the answer
  int confirmation_runs = 1;   // seeds base.seed + i (the first shares the design runs' packing); their mean is the confirmed angle
  // When set, run r writes into OUTPUT_DIR/runs/<run id>/ and the confirmation into
  // OUTPUT_DIR/confirm_<i>/; runs.csv (design + responses + predictions) and material.yaml are
  // written into OUTPUT_DIR. Empty: nothing but material_yaml is written.
  std::string output_dir;
  std::string material_yaml;   // the calibrated material file (empty = not written)
  std::string material_name;   // empty = base.material.name
  // Where the default runner (AorCalibrationCallbacks::runner empty) runs the simulations:
  // backend local | slurm, max_processes (local, 2 by default), the Slurm settings, the campaign
  // folder, resume and retries (campaign/campaign.hpp).
  static campaign::CampaignOptions default_campaign() {
    campaign::CampaignOptions c;
    c.max_processes = 2;
    return c;
  }
  campaign::CampaignOptions campaign = default_campaign();

  static StepwiseOptions default_stepwise() {
    StepwiseOptions s;
    s.coding = Coding::Unit;  // seed 001 eq. 25
    s.response_name = "AoR";
    return s;
  }
  // Throws std::invalid_argument naming the field: design, parameters (empty, parameters[i].name
  // unknown or empty or repeated, parameters[i].lo/.hi non-finite, lo > hi, a value the AorConfig
  // rejects, a parameter the contact model does not read), levels, runs, model, target_angle_deg,
  // target_std_deg, confirmation_runs, recording_set (file missing), campaign.<field>
  // (CampaignOptions::validate). Does not read the set.
  void validate() const;
};

struct CalibrationProgress {
  std::string phase;       // design, run, fit, inverse, confirm, write, done
  std::string run_id;      // run_000.. or confirm_0.. during run / confirm
  std::size_t run = 0;     // index within the batch
  std::size_t runs = 0;    // batch size
  AorProgress aor;         // the reporting run's own progress (phase run / confirm)
  double fraction_done = 0;  // 0..1 of the whole campaign
  std::string message;
};
using CalibrationProgressFn = std::function<void(const CalibrationProgress&)>;
// Called once per finished simulation (design runs and confirmations), e.g. to publish it, with
// the values of the calibrated parameters (space order) that run was given.
using CalibrationRunFn = std::function<void(const std::string& run_id, const std::vector<double>& values,
                                            const AorConfig&, const AorResult&)>;

struct AorCalibrationResult {
  std::string design;
  ParameterSpace space;
  Eigen::MatrixXd points;               // design, physical, one run per row
  std::vector<std::string> run_ids;     // run_000, ...
  std::vector<AorResult> runs;          // one per row
  Eigen::VectorXd angles;               // deg; NaN where a run failed
  int failed_runs = 0;

  ResponseModel model;                  // fitted on the runs that succeeded
  std::string model_kind;               // linear | quadratic | stepwise
  std::string stepwise_log;
  Eigen::VectorXd predicted;            // model at every design point
  double r_squared = 0;

  bool has_morris = false;              // Morris design with every run successful
  MorrisResult morris;

  Target target;
  std::string target_source;            // "request" or "SET/manifest.yaml#id"
  double gravity = 0;                   // m/s^2 the runs used

  InverseResult inverse;                // answer, predicted, uncertainty box, message
  std::vector<double> answer() const;   // inverse.point as a vector

  bool confirmed = false;               // a confirmation run succeeded
  std::vector<AorResult> confirmation;
  double confirmed_angle_deg = std::numeric_limits<double>::quiet_NaN();
  double confirmed_angle_std_deg = std::numeric_limits<double>::quiet_NaN();  // over sections
  // |confirmed - target| <= target std; without a confirmation, inverse.reachable.
  bool within_target_std = false;

  AorConfig calibrated;                 // base with the answer applied: what material.yaml holds
  std::string material_yaml;            // written file ("" = none)
  std::string runs_csv;                 // written file ("" = none)
  std::string aor_config_yaml;          // the calibrated AorConfig (AorConfig::load), "" = none
  std::vector<std::string> warnings;

  std::string summary() const;          // a few lines for logs and service messages
};

struct AorCalibrationCallbacks {
  AorBatchRunner runner;           // empty = campaign_batch_runner(options.campaign)
  CalibrationProgressFn progress;  // optional
  CalibrationRunFn on_run;         // optional
};

// Throws std::invalid_argument for bad options (see validate), RecordingError for a bad recording
// set, std::runtime_error when too few runs succeed to fit the model (the message lists the
// first failures).
AorCalibrationResult run_aor_calibration(const AorCalibrationOptions& options,
                                         const AorCalibrationCallbacks& callbacks = {});

// The design the pipeline runs for these options (validated), without running it.
Design make_aor_design(const AorCalibrationOptions& options);

// The target and the runs' base config for these options: the request's target, or the
// recording set's angle_of_repose recording with its conditions applied to options.base.
struct AorTarget {
  Target target;
  std::string source;
  AorConfig base;
  std::vector<std::string> warnings;
};
AorTarget resolve_aor_target(const AorCalibrationOptions& options);

// ------------------------------------------------------------------ material files
// The YAML of a calibrated material: the material / interaction / contact state of the calibrated
// AorConfig under the same keys AorConfig::from_yaml reads, plus a `calibration:` block (design,
// ranges, answer and interval, target, model terms and coefficients, R^2, Morris, confirmation):
//   material, wall_material: {name, density, youngs_modulus, poisson_ratio}
//   particles: {d50, size_distribution (when given), shape}
//   contact: {normal, damping, tangential, rolling, adhesion, bond}
//   particle_particle / particle_wall: {restitution, friction, rolling_friction,
//     tangential_stiffness_ratio, hysteretic_lambda, surface_energy, adhesive_distance,
//     adhesive_force_fraction}
//   calibration: {...}  (read back into MaterialFile::calibrated and ::calibration_yaml)
// The whole calibrated AoR test is written beside runs.csv as calibrated_aor.yaml
// (AorConfig::to_yaml), for AorConfig::load and RunAor's config_yaml.
struct MaterialFile {
  Material material;
  Material wall_material;
  bool has_wall_material = false;
  double d50 = 0;                   // 0 = not given
  std::string size_distribution_yaml;
  std::string shape;                // "" = not given
  ContactModelSpec contact;
  Interaction particle_particle, particle_wall;
  std::map<std::string, double> calibrated;  // calibration.parameters.<name>.value
  std::string calibration_yaml;              // the calibration block as YAML text ("" = none)
  // Copies materials, particles (what is given), contact and both interactions into a config.
  void apply_to(AorConfig& config) const;
};
// Throws std::runtime_error when the file cannot be written.
void write_material_yaml(const std::string& path, const AorCalibrationResult& result,
                         const std::string& material_name = "");
// Throws std::runtime_error naming the file for a missing / unreadable file and
// std::invalid_argument naming FILE: key for a missing key or a bad value.
MaterialFile read_material_yaml(const std::string& path);

}  // namespace regolith::calibration
