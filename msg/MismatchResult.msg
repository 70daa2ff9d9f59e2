# Result of /explain_mismatch (discrepancy::analyse_triaxial; doc/mismatch.md), latched on
# mismatch/result. The report folder holds the same as files (report.md, result.yaml, CSV tables).
std_msgs/Header header
string run_id
bool ok                           # the analysis reached a verdict
string message                    # what failed when not ok
string verdict                    # nothing_missing | <candidate name> | unexplained
string sentence                   # where the baseline deviates, how, with numbers
string conclusion                 # the answer in a sentence
string winner                     # the missing mechanism, or a pair "a+b"; "" when nothing is missing or none explains it
string winner_parameter           # its parameter, with its unit, e.g. "rolling_friction (-)" (a pair: both, comma-separated)
float64 winner_value              # its fitted strength (a pair: its first member's; 0 without a winner)
float64[] winner_values           # the strengths of the mechanisms switched on (one, or a pair's two)
string winner_description         # the strength as a person reads it
string recording_set              # the manifest read
string baseline_material          # the material file
string[] free_parameter_names     # the baseline's calibrated parameters
float64[] baseline_free_values    # calibrated on all recordings without a new mechanism
float64[] baseline_free_lower
float64[] baseline_free_upper
float64[] winner_free_values      # refitted with the winner (empty without one)
float64 baseline_chi2
int32 dof
float64 baseline_p_value
float64 baseline_aic
float64 baseline_heldout_chi2     # leave-one-condition-out, noise units
float64 baseline_heldout_rms
float64 improved_chi2             # the winner re-simulated (0 without a winner)
float64 improved_heldout_rms      # the winner's held-out rms (0 without a winner)
regolith/MismatchCandidate[] candidates   # ranked: winner, fitted, screened, unavailable
regolith/MismatchResidual[] before        # the baseline re-simulated
regolith/MismatchResidual[] after         # the winner re-simulated (empty without one)
string report_dir                 # report.md, result.yaml, residuals.csv, candidates.csv, ...
string material_yaml              # the improved material (report_dir/material.yaml); "" without a winner
string[] approximations           # what the protocol could not reproduce of the recordings
string[] notes
uint32 runs
uint32 failed_runs
float64 seconds                   # wall time of the analysis
