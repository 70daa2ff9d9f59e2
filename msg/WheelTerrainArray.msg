# Every wheel of a rover (or the rig's one) at one coupling step (wheel_contact_node ~wheel_array).
std_msgs/Header header
regolith/WheelTerrain[] wheels
