# Result of one angle-of-repose test (funnel or lifted cylinder).
std_msgs/Header header
string run_id
string method                       # "funnel" | "cylinder_lift"
float64 angle_of_repose_deg         # mean over all half-sections (Welsch M-estimator line fits)
float64 angle_of_repose_std_deg     # standard deviation over the half-sections
uint32 sections
string[] parameter_names            # the parameters this run used
float64[] parameter_values
float64 gravity_m_s2
uint32 particles
float64 simulated_time_s
float64 wall_time_s
float64[] profile_radius_m          # averaged pile surface, from the axis
float64[] profile_height_m
string output_dir                   # where CSV, PNG and VTK of this run were written
