#pragma once
// The mismatch analysis of a recording set against a baseline model (doc/mismatch.md), for
// triaxial sets and angle-of-repose sets; one pipeline (analysis.cpp) over a protocol adapter
// (protocol.hpp: the recordings at their conditions, the observables, the simulations):
//
//   baseline  the baseline's free parameters (default: friction) calibrated on all recordings at
//             once, each recording simulated at its own conditions: a factorial design, one
//             quadratic response surface per recording and observable (log units for stresses),
//             the inverse problem of calibration::solve_inverse in units of the combined noise.
//   noise     measured std (the recording's *_std, else its series, else an assumed fraction);
//             simulation scatter from re-runs at other packing seeds at the baseline answer,
//             pooled over recordings; combined s^2 = s_meas^2 + s_sim^2 (1 + 1/n), n the runs the
//             prediction averages (the recording's own packing counts once).
//   locate    z = (measured - simulated) / s per recording and observable; the chi-square of the
//             baseline and its p-value; per observable the condition variable the z follow
//             (correlation over the recordings), said in a sentence with the numbers.
//   screen    each available candidate's signature: the change of every observable at every
//             recording when its parameter moves from off to a screening value (same packing
//             seed), in noise units, against the residual pattern after the directions the
//             baseline's free parameters can already move are projected out: the chi-square a
//             best amplitude would remove.
//   select    the likely few fitted: free parameters + the candidate's strength on a small design,
//             full fit, leave-one-condition-out held-out z, AIC = chi2 + 2 k. "Nothing is missing"
//             when the baseline is within noise (p >= alpha); otherwise the candidate with the
//             best held-out chi-square among those that gain >= min_aic_gain in AIC.
//   refit     the winner at its fitted values re-simulated at every recording (all seeds): the
//             before / after residuals, the improved material file.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "calibration/aor_calibration.hpp"
#include "calibration/inverse.hpp"
#include "calibration/parameter_space.hpp"
#include "calibration/triaxial_calibration.hpp"
#include "discrepancy/candidates.hpp"
#include "discrepancy/observables.hpp"

namespace regolith::discrepancy {

struct AnalysisOptions {
  std::string recording_set;                      // folder or manifest.yaml
  std::string baseline_material;                  // material file (calibration::read_material_yaml); "" = base as is
  TriaxialConfig base;                            // protocol settings: sample, preparation, run control
  // The angle-of-repose protocol's settings (method, geometry, particle count, run control) for
  // angle_of_repose sets; the baseline material's physics and each recording's conditions replace
  // theirs.
  AorConfig aor_base;
  // TriaxialConfig parameters set after the baseline material is applied (e.g. a softer
  // youngs_modulus for a practical time step); the report lists them.
  std::vector<std::pair<std::string, double>> overrides;
  std::vector<calibration::ParameterRange> free;  // baseline parameters to calibrate; empty = friction 0.1..1.0
  std::vector<std::string> candidates;            // library names; empty = the whole library
  TargetOptions targets;
  int baseline_levels = 4;                        // factorial levels per free parameter (1 parameter), else LHS
  int design_seeds = 1;                           // packing seeds of every design point (common random numbers)
  int noise_seeds = 2;                            // further seeds at the baseline answer (simulation scatter)
  int max_fits = 2;                               // candidates fitted after screening
  // Fit the pair of the two best fitted candidates when each gains min_aic_gain on its own and the
  // better one still leaves the recordings beyond noise (p < alpha); the pair wins only if it
  // gains min_aic_gain over that one and predicts held-out conditions better.
  bool fit_pairs = true;
  double alpha = 0.01;                            // baseline p-value below which it is beyond noise
  double min_aic_gain = 6;                        // AIC a candidate must gain over the baseline
  std::uint64_t seed = 101;                       // first packing seed (then seed + 1, ...)
  int max_processes = 0;                          // runs at once (0 = number of CPUs)
  calibration::TriaxialBatchRunner runner;        // empty = runs in threads of this process
  calibration::AorBatchRunner aor_runner;         // angle of repose; empty = threads of this process
  double assumed_angle_std_deg = 1.0;             // an angle without angle_of_repose_deg_std: this
  calibration::InverseOptions inverse;
  std::string output_dir;                         // runs.csv etc. (the report is report.hpp's)
  std::function<void(const std::string&)> progress;  // one line per step
  // std::invalid_argument naming the option: unknown candidate, bad ranges, counts (free
  // parameters against the triaxial protocol's names).
  void validate() const;
  // The same for an angle-of-repose analysis (free parameters against AorConfig's names).
  void validate_aor() const;
};

struct ResidualRow {
  std::string recording, observable, part;
  double condition = 0;                 // the primary condition: confining stress (Pa) | gravity (m/s^2)
  double measured = 0, simulated = 0;   // observable units
  double sigma = 0;                     // combined noise in the compared units (log for stresses)
  double z = 0;                         // (measured - simulated) / sigma in the compared units
};

struct Trend {                          // how one observable's residual follows a condition variable
  std::string observable, variable;
  double correlation = 0, slope = 0;    // slope of z per unit of the variable (per e-fold for log variables)
  bool log_variable = false;
};

struct CandidateOutcome {
  std::string name;                     // a library name, or "a+b" for a pair
  std::vector<std::string> members;     // a pair's two candidates (empty for one)
  std::string status;                   // unavailable | screened | fitted | winner
  std::string why;                      // why it is not the winner (or why unavailable)
  double screening_value = 0, off_value = 0;
  std::vector<double> signature;        // per residual item, noise units
  double screening_gain = 0;            // chi-square a best amplitude removes (linear)
  double screening_cosine = 0;          // of signature and residual, baseline directions removed
  double screening_amplitude = 0;       // best amplitude (1 = the screening value)
  // fitted
  bool fitted = false;
  std::vector<double> free_values;      // the baseline parameters refitted with it
  double strength = 0, strength_lo = 0, strength_hi = 0;  // a pair: its first member's
  std::vector<double> strengths;        // a pair: both members' strengths (members' order)
  double chi2 = 0, aic = 0, heldout_chi2 = 0, heldout_rms = 0;
  std::vector<double> heldout_z;        // per residual item
  std::size_t runs = 0;
};

struct PhaseTime { std::string phase; double seconds = 0; std::size_t runs = 0; };

struct AnalysisResult {
  bool ok = false;
  std::string message;
  std::string protocol = "triaxial";    // triaxial | angle_of_repose
  std::string condition_name = "confining_stress_pa";  // what ResidualRow::condition is
  std::vector<ObservableInfo> observables;  // compared, in sim_scatter's order
  std::string verdict;                  // nothing_missing | <candidate name> | <a>+<b> | unexplained
  std::string sentence;                 // locate: what deviates, how, with numbers
  std::string conclusion;               // the answer in a sentence
  std::string manifest, material;
  std::vector<std::string> free_names;
  std::vector<double> free_values, free_lo, free_hi;   // baseline calibration
  std::vector<std::string> item_recording, item_observable;  // residual items
  std::vector<double> sim_scatter;      // per observable of `observables` (compared units; NaN: none)
  std::vector<ResidualRow> before, after;             // re-simulated baseline / winner
  std::vector<double> baseline_heldout_z;
  double baseline_chi2 = 0, baseline_p = 0, baseline_aic = 0, baseline_heldout_rms = 0, baseline_heldout_chi2 = 0;
  double after_chi2 = 0, after_heldout_rms = 0;
  int dof = 0;
  std::vector<Trend> trends;
  std::vector<CandidateOutcome> candidates;  // ranked: winner first, then fitted, screened, unavailable
  std::string winner;                   // "" unless verdict is a candidate (or a pair "a+b")
  double strength = 0;                  // the winner's (a pair: its first member's)
  std::vector<std::string> winner_members;  // the candidates switched on (one, or a pair's two)
  std::vector<double> winner_strengths;     // their strengths
  std::vector<double> winner_free_values;
  TriaxialConfig winner_config;         // base with the winner at the first recording's conditions (triaxial)
  AorConfig winner_aor_config;          // the same for an angle-of-repose analysis
  std::vector<std::string> approximations, notes;
  std::vector<PhaseTime> timings;
  std::size_t runs = 0, failed_runs = 0;
  double seconds = 0;
  // curves for the plots: per recording, measured and simulated (before / after, design seed);
  // triaxial: axial strain, q, volumetric strain; angle of repose: radius, surface height (ev empty)
  struct Curve { std::vector<double> strain, q, ev; };
  std::vector<Curve> measured_curves, before_curves, after_curves;
  std::vector<std::string> recording_ids;
  std::vector<double> confining_stresses;  // per recording, the primary condition (condition_name)
};

// Throws std::invalid_argument (options), RecordingError (set: file, line, key) and
// std::runtime_error / std::invalid_argument naming the baseline material file when it does not
// load. Failed simulations do not throw: they are counted, and too few good runs give ok = false.
AnalysisResult analyse_triaxial(const AnalysisOptions& options);
// The angle-of-repose analysis of a set's angle_of_repose recordings (the same pipeline; the
// observable is the angle, the conditions gravity, grain size and the apparatus; doc/mismatch.md).
// Throws as analyse_triaxial does (RecordingError for a set without angle_of_repose recordings).
AnalysisResult analyse_angle_of_repose(const AnalysisOptions& options);
// The analysis the set asks for: triaxial for a set of triaxial recordings, angle of repose for a
// set of angle_of_repose recordings. A set that mixes them, or that holds a recording of a test
// the analysis does not simulate, is refused with a RecordingError naming the manifest, the
// recording's line and the key `test`.
AnalysisResult analyse_recordings(const AnalysisOptions& options);
// "triaxial" or "angle_of_repose": what analyse_recordings runs for this set (same refusals).
std::string analysis_protocol_of(const RecordingSet& set);

// Upper tail of the chi-square distribution with dof degrees of freedom at x.
double chi_square_p_value(double x, int dof);
// A batch runner that runs the configurations in up to `threads` threads of this process.
calibration::TriaxialBatchRunner threaded_triaxial_runner(int threads);
calibration::AorBatchRunner threaded_aor_runner(int threads);

}  // namespace regolith::discrepancy
