# Progress of a long-running protocol (angle of repose, triaxial, calibration), published while it runs.
std_msgs/Header header
string task                 # e.g. "run_aor", "calibrate", "run_triaxial"
string run_id               # which run of a design (empty for a single test)
string phase                # e.g. "fill", "settle", "discharge", "shear", "fit"
float64 simulated_time_s
float64 kinetic_energy_j
uint32 particles
uint32 particles_settled
float64 fraction_done       # 0..1 of the whole task
string message
