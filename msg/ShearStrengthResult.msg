# Result of ~run_shear (latched on ~shear/result). SI units.
std_msgs/Header header
string bed_id
float64[] normal_pressures_pa     # one shear curve per normal pressure
uint32[] curve_offsets            # curve k is points [curve_offsets[k], curve_offsets[k + 1])
float64[] displacement_m          # all curves, concatenated
float64[] shear_stress_pa
float64[] peak_shear_stress_pa    # one per normal pressure
float64 cohesion_pa               # Mohr-Coulomb c
float64 friction_angle_deg        # Mohr-Coulomb phi
float64 shear_modulus_k_m         # Janosi's shear deformation modulus K
float64 r_squared                 # of the Mohr-Coulomb fit
string output_dir
string[] warnings
