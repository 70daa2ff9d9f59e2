# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed8/bed/bed.yaml
grains: 6254
recycling:
  shifts: 17
  removed: 9103
  inserted: 9033
  max_grains: 6254
gravity_m_s2: 9.81
set_slip: 0.3
normal_load_set_n: 2.943
wheel_radius_m: 0.015
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 8
coupling_period_s: 0.0002
window_s: [1.53, 3.63]
travel_m: 0.2937196916
sinkage_m: {mean: -0.0001788864037, std: 0.00068491048, n: 410}
slip: {mean: 0.3, std: 2.743183142e-15, n: 410}
drawbar_pull_n: {mean: 0.4646262377, std: 0.3227168389, n: 410}
ground_fx_n: {mean: 0.4646262377, std: 0.3227168389, n: 410}
normal_load_n: {mean: 2.941959067, std: 0.4420139303, n: 410}
driving_torque_nm: {mean: 0.0146422269, std: 0.004909188658, n: 410}
ground_torque_nm: {mean: 0.0146422269, std: 0.004909188658, n: 410}
contacts: {mean: 7.000985879, std: 2.080234462, n: 410}
entry_angle_rad: {mean: 0.3756341939, std: 0.1010709315, n: 410}
exit_angle_rad: {mean: 0.139518051, std: 0.1169190598, n: 410}
patch_length_m: {mean: 0.007546130578, std: 0.002324670614, n: 410}
wall_seconds: 232.1187919
simulated_seconds: 3.63001379
shares: {ground_dem: 0.970265655, bullet: 0.008652946475, exchange: 0.0004746897143}
