# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed1/bed/bed.yaml
grains: 6295
recycling:
  shifts: 8
  removed: 8631
  inserted: 8611
  max_grains: 6295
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
sinkage_m: {mean: -0.0005212563116, std: 0.0005211892005, n: 410}
slip: {mean: 0.3, std: 2.62356239e-15, n: 410}
drawbar_pull_n: {mean: 0.3517164684, std: 0.3117119204, n: 410}
ground_fx_n: {mean: 0.3517164684, std: 0.3117119204, n: 410}
normal_load_n: {mean: 2.945982911, std: 0.4738723781, n: 410}
driving_torque_nm: {mean: 0.0130494957, std: 0.004535359453, n: 410}
ground_torque_nm: {mean: 0.0130494957, std: 0.004535359453, n: 410}
contacts: {mean: 7.195563543, std: 2.265359303, n: 410}
entry_angle_rad: {mean: 0.3828683888, std: 0.1082433858, n: 410}
exit_angle_rad: {mean: 0.1546860639, std: 0.12819932, n: 410}
patch_length_m: {mean: 0.00786276237, std: 0.002462843463, n: 410}
wall_seconds: 325.6701828
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9711326371, bullet: 0.008889236512, exchange: 0.0004828405832}
