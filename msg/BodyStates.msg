# The two-process coupling, wheel node -> terrain node, once per coupling step: the driven bodies'
# poses and twists the DEM advances from (explicit, staggered coupling). The terrain node answers
# with BodyLoads carrying the same step. Bed frame, SI units; float64 throughout, so the values
# reach the DEM with the same bits as in one process.
std_msgs/Header header
uint64 step                       # coupling step index, 0 at the first exchange after attach_bodies
float64 period_s                  # simulated time the DEM advances (whole substeps covering it)
string[] names                    # the bodies, in AttachBodies order
geometry_msgs/Pose[] poses        # reference point and orientation (body -> bed)
geometry_msgs/Twist[] twists      # linear: of the reference point; angular: bed frame
