# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.3
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.0669905156
sinkage_m: {mean: 0.001881943367, std: 0.0004875100762, n: 118}
slip: {mean: 0.3, std: 5.420216575e-15, n: 118}
drawbar_pull_n: {mean: 0.1980421088, std: 0.1179702268, n: 118}
ground_fx_n: {mean: 0.1980421088, std: 0.1179702268, n: 118}
normal_load_n: {mean: 1.612908703, std: 0.2984241385, n: 118}
driving_torque_nm: {mean: 0.02076729714, std: 0.006037011015, n: 118}
ground_torque_nm: {mean: 0.02076729714, std: 0.006037011015, n: 118}
contacts: {mean: 19.91039548, std: 2.962439838, n: 118}
entry_angle_rad: {mean: 0.4006731289, std: 0.03888370785, n: 118}
exit_angle_rad: {mean: 0.1540836604, std: 0.0747045839, n: 118}
patch_length_m: {mean: 0.02171526409, std: 0.002864441935, n: 118}
wall_seconds: 1278.230583
simulated_seconds: 1.350125509
shares: {ground_dem: 0.9962831113, bullet: 0.002124487905, exchange: 0.0001192348791}
