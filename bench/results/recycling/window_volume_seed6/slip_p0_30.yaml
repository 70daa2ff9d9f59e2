# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed6/bed/bed.yaml
grains: 6267
recycling:
  shifts: 17
  removed: 9088
  inserted: 8927
  max_grains: 6267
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
sinkage_m: {mean: 4.488473811e-05, std: 0.0004995618367, n: 410}
slip: {mean: 0.3, std: 2.716866115e-15, n: 410}
drawbar_pull_n: {mean: 0.3912948379, std: 0.2756330037, n: 410}
ground_fx_n: {mean: 0.3912948379, std: 0.2756330037, n: 410}
normal_load_n: {mean: 2.945030875, std: 0.3948199561, n: 410}
driving_torque_nm: {mean: 0.01371814054, std: 0.004624805379, n: 410}
ground_torque_nm: {mean: 0.01371814054, std: 0.004624805379, n: 410}
contacts: {mean: 7.624297818, std: 2.102133244, n: 410}
entry_angle_rad: {mean: 0.3905094596, std: 0.1141691402, n: 410}
exit_angle_rad: {mean: 0.1457669918, std: 0.1099249826, n: 410}
patch_length_m: {mean: 0.007840437134, std: 0.002361577375, n: 410}
wall_seconds: 158.0184085
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9678808194, bullet: 0.008979693504, exchange: 0.0004484900379}
