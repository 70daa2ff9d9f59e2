# The two-process coupling, terrain node -> wheel node: what each body received from the grains
# over the coupling step of BodyStates.step (mean over the substeps), in the same order.
std_msgs/Header header
uint64 step                       # = the BodyStates.step it answers
float64 duration_s                # simulated time the means are over
uint32 substeps                   # DEM steps taken
float64 dem_time_s                # the bed world's clock after the step
string[] names
geometry_msgs/Wrench[] wrenches   # force (N) and torque about the reference point (N m), bed frame
uint32[] contacts                 # grains touching each body at the end of the step
# The contact patch of each body at the end of the step (coupling/wheel_metrics.hpp
# contact_patch, computed where the grains are): forward = axle x up, up against gravity, the
# axle the body frame's y axis. Angles from the downward vertical, positive forward (entry) and
# behind (exit).
uint32[] patch_grains
float64[] patch_length_m
float64[] patch_width_m
float64[] entry_angle_rad
float64[] exit_angle_rad
bool ok                           # false: the DEM step failed (message says why); wrenches zero
string message
float64 dem_wall_s                # wall time the terrain node spent advancing the DEM for this step
