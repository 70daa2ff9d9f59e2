# One wheel's interaction with the bed, per coupling step (wheel_contact_node ~wheels and the
# elements of ~wheel_array). Wheel frame conventions: x forward (direction of travel), z up in the
# bed frame. SI units, angles in rad.
std_msgs/Header header
string wheel                      # the URDF link
float64 sinkage_m                 # undisturbed surface (bed's initial height map under the wheel
                                  # centre) minus the lowest point of the wheel's rim, >= 0 in contact
float64 slip                      # 1 - v / (omega r): v the wheel centre's forward speed, omega its
                                  # spin about its axle, r its radius (0 when omega r is 0)
float64 drawbar_pull_n            # forward (x) DEM force on the wheel: traction minus resistance
float64 driving_torque_nm         # torque about the axle the DEM resists with (= motor torque at
                                  # steady state), positive opposing forward rolling
float64 normal_load_n             # upward (z) DEM force on the wheel
float64 contact_length_m          # extent of the contact patch along x (grains touching the wheel)
float64 contact_width_m           # extent of the contact patch along the axle
float64 entry_angle_rad           # angle from the downward vertical to the front end of the patch
float64 exit_angle_rad            # angle from the downward vertical to the rear end (positive behind)
uint32 grains_in_contact
geometry_msgs/Vector3 force_n     # the mean DEM force of the last coupling step, bed frame
geometry_msgs/Vector3 torque_nm   # about the wheel centre, bed frame
float64 angular_velocity_rad_s    # spin about the axle
float64 forward_velocity_m_s
