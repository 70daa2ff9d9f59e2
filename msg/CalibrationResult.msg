# Result of a calibration: a design run, a response model fitted, the inverse problem solved and confirmed.
std_msgs/Header header
string design                       # "factorial" | "morris" | "lhs"
uint32 runs
string response_model               # the fitted model, human readable
float64 r_squared
string[] parameter_names
float64[] parameter_values          # the answer
float64[] parameter_lower           # its uncertainty interval (targets within 1 std)
float64[] parameter_upper
float64 target_angle_deg
float64 predicted_angle_deg         # by the response model at the answer
float64 confirmed_angle_deg         # by re-running the simulation at the answer
float64 confirmed_angle_std_deg
bool within_target_std
string[] morris_factor_names        # Morris only: mu* and sigma per factor
float64[] morris_mu_star
float64[] morris_sigma
string material_yaml                # path of the material file written
string target_source                # "request" or "MANIFEST#recording_id"
float64 target_std_deg
float64 gravity_m_s2                # the runs used
string method                       # AoR method of the runs
float64[] design_points             # runs x parameters, row-major, physical values
float64[] run_angles_deg            # one per design run (NaN where a run failed)
uint32 failed_runs
string output_dir                   # runs.csv, material.yaml and every run's files
string[] warnings
