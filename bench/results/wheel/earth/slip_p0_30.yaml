# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0.3
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.00220008296
sinkage_m: {mean: -0.000961195524, std: 8.73307471e-05, n: 21}
slip: {mean: 0.3, std: 1.110223025e-16, n: 21}
drawbar_pull_n: {mean: 1.154734006, std: 0.03377355251, n: 21}
ground_fx_n: {mean: 1.154734006, std: 0.03377355251, n: 21}
normal_load_n: {mean: 3.879883814, std: 0.06648018501, n: 21}
driving_torque_nm: {mean: 0.02769129941, std: 0.001120861412, n: 21}
ground_torque_nm: {mean: 0.02769129941, std: 0.001120861412, n: 21}
contacts: {mean: 6.633333333, std: 0.4830458915, n: 21}
entry_angle_rad: {mean: 0.155694483, std: 0.01762407675, n: 21}
exit_angle_rad: {mean: 0.1582121159, std: 0.02452329301, n: 21}
patch_length_m: {mean: 0.006251028443, std: 0.0007297214026, n: 21}
wall_seconds: 930.2823897
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9870874383, bullet: 0.0115236988, exchange: 0.0004330281423}
