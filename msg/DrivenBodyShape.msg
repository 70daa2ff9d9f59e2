# A driven body's boundary in the DEM (AttachBodies.srv), in the body's own frame with the
# reference point at its origin. (Message names stay apart from the core's structs: both live in
# namespace regolith::.) A wheel's axle is the body frame's y axis (URDF wheel links turned
# so by the wheel node).
string name                       # e.g. the URDF link
string type                       # "cylinder" | "grouser_cylinder" | "mesh"
float64 radius_m                  # cylinder, grouser_cylinder: rim radius (grousers stand on it)
float64 width_m                   # along the axle
uint32 grousers                   # grouser_cylinder: count around the rim
float64 grouser_height_m
float64 grouser_thickness_m
string mesh_file                  # mesh: STL / OBJ path (read by the terrain node)
float64 mesh_scale                # mesh: scale of its coordinates (0 = 1)
