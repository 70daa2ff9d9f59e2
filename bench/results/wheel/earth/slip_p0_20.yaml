# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0.2
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.002514380525
sinkage_m: {mean: -0.0008968846116, std: 0.0001096112458, n: 21}
slip: {mean: 0.2, std: 8.950904183e-17, n: 21}
drawbar_pull_n: {mean: 1.013702977, std: 0.04880343371, n: 21}
ground_fx_n: {mean: 1.013702977, std: 0.04880343371, n: 21}
normal_load_n: {mean: 3.875155293, std: 0.07521366716, n: 21}
driving_torque_nm: {mean: 0.02537254192, std: 0.0009011175181, n: 21}
ground_torque_nm: {mean: 0.02537254192, std: 0.0009011175181, n: 21}
contacts: {mean: 6.195238095, std: 0.4005947959, n: 21}
entry_angle_rad: {mean: 0.1442199725, std: 0.0212575782, n: 21}
exit_angle_rad: {mean: 0.1291863955, std: 0.02371597482, n: 21}
patch_length_m: {mean: 0.005449644952, std: 0.0006227890911, n: 21}
wall_seconds: 872.7183905
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9891754902, bullet: 0.00898942218, exchange: 0.0006040349438}
