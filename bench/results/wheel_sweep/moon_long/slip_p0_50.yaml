# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.5
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.04785036828
sinkage_m: {mean: 0.002770179916, std: 0.0005035320389, n: 118}
slip: {mean: 0.5, std: 5.475787334e-15, n: 118}
drawbar_pull_n: {mean: 0.1998022142, std: 0.1228956425, n: 118}
ground_fx_n: {mean: 0.1998022142, std: 0.1228956425, n: 118}
normal_load_n: {mean: 1.614473842, std: 0.3986770625, n: 118}
driving_torque_nm: {mean: 0.02233612572, std: 0.008432920274, n: 118}
ground_torque_nm: {mean: 0.02233612572, std: 0.008432920274, n: 118}
contacts: {mean: 16.39525424, std: 2.247339438, n: 118}
entry_angle_rad: {mean: 0.4507412084, std: 0.03613872938, n: 118}
exit_angle_rad: {mean: 0.1612400731, std: 0.09471124363, n: 118}
patch_length_m: {mean: 0.02376748712, std: 0.003967332672, n: 118}
wall_seconds: 558.9180945
simulated_seconds: 1.350125509
shares: {ground_dem: 0.9972235098, bullet: 0.001222109858, exchange: 7.62188278e-05}
