# One drained triaxial compression test at one confining stress (an element of
# regolith/TriaxialCompressionResult.tests). SI units; compression positive, volumetric strain positive in
# contraction (data/recordings/FORMAT.md); q = sigma_axial - sigma_lateral.
bool ok                               # false: the test failed, error says why (scalars then NaN)
string error
float64 confining_stress_pa           # sigma3, held by the lateral servo
float64 peak_deviatoric_stress_pa
float64 axial_strain_at_peak
float64 residual_deviatoric_stress_pa # mean q over the last residual_strain_window of axial strain
float64 axial_strain_rate_1_s
float64 inertial_number               # of the shearing (quasi-static below about 1e-3)
float64 servo_error_mean              # |sigma_lateral - sigma3| / sigma3 over the curve
float64 servo_error_max
float64 porosity_target
float64 porosity                      # of the cell at the end of consolidation
float64 porosity_core                 # of the core one largest diameter away from the boundaries
float64 sample_height_m               # at the start of shearing
float64 sample_diameter_m
uint32 particles
uint32 bonds_created                  # parallel bonds made at the end of consolidation
uint32 bonds_broken                   # of those, broken during shearing
float64 simulated_time_s
float64 wall_time_s
string output_dir                     # curve.csv, particles.csv, result.yaml of this test
string[] warnings
# The curve: one point per output_strain_interval of axial strain (stresses averaged over it).
float64[] axial_strain
float64[] deviatoric_stress_pa
float64[] volumetric_strain
float64[] sigma_axial_pa
float64[] sigma_lateral_pa
float64[] servo_error                 # signed (sigma_lateral - sigma3) / sigma3
uint32[] bonds_intact
