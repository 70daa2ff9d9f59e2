# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.09570073657
sinkage_m: {mean: -6.056785186e-05, std: 0.0005893551465, n: 118}
slip: {mean: -1.065437757e-14, std: 5.621156885e-15, n: 118}
drawbar_pull_n: {mean: -0.04404604231, std: 0.1321677987, n: 118}
ground_fx_n: {mean: -0.04404604231, std: 0.1321677987, n: 118}
normal_load_n: {mean: 1.599211355, std: 0.2547497264, n: 118}
driving_torque_nm: {mean: 0.008874619535, std: 0.004538598924, n: 118}
ground_torque_nm: {mean: 0.008874619535, std: 0.004538598924, n: 118}
contacts: {mean: 18.38853107, std: 2.222955073, n: 118}
entry_angle_rad: {mean: 0.3360098843, std: 0.04052072748, n: 118}
exit_angle_rad: {mean: 0.07437841068, std: 0.0492739587, n: 118}
patch_length_m: {mean: 0.01614691936, std: 0.002832257969, n: 118}
wall_seconds: 471.2060925
simulated_seconds: 1.350125509
shares: {ground_dem: 0.996576273, bullet: 0.001599211685, exchange: 0.0001345530693}
