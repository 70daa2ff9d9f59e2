# Result of ~run_plate_sinkage (latched on ~plate_sinkage/result). SI units.
std_msgs/Header header
string bed_id
float64[] plate_sizes_m           # b of each plate (radius or half width as the protocol defines)
uint32[] curve_offsets            # curve k is points [curve_offsets[k], curve_offsets[k + 1])
float64[] sinkage_m               # all curves, concatenated
float64[] pressure_pa
float64 k_c                       # Bekker cohesive modulus, N/m^(n+1)
float64 k_phi                     # Bekker frictional modulus, N/m^(n+2)
float64 n                         # sinkage exponent
float64 r_squared                 # of the fit over every point
string output_dir                 # curves, fit and plots
string[] warnings
