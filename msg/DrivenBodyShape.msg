# A driven body's boundary in the DEM (AttachBodies.srv), in the body's own frame with the
# reference point at its origin. (Message names stay apart from the core's structs: both live in
# namespace regolith::.) A wheel's axle is the body frame's y axis (URDF wheel links turned
# so by the wheel node).
string name                       # e.g. the URDF link
string type                       # "cylinder" | "mesh"
float64 radius_m                  # cylinder: rim radius (grousers stand on it); mesh: largest
                                  # distance from the axle
float64 width_m                   # along the axle
uint32 grousers                   # cylinder: plates across the tread, evenly spaced (0 = smooth)
float64 grouser_height_m          # above the rim
float64 grouser_thickness_m       # along the tread
string mesh_file                  # mesh: STL / OBJ path, resolved (read by the terrain node)
geometry_msgs/Vector3 mesh_scale  # mesh: per-axis scale of its coordinates
