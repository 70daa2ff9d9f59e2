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
bool ok                           # false: the DEM step failed (message says why); wrenches zero
string message
float64 dem_wall_s                # wall time the terrain node spent advancing the DEM for this step
