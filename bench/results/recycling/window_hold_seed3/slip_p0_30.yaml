# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed3/bed/bed.yaml
grains: 6179
recycling:
  shifts: 17
  removed: 9024
  inserted: 9044
  max_grains: 6199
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
sinkage_m: {mean: -0.0007493387737, std: 0.0008021108705, n: 410}
slip: {mean: 0.3, std: 2.952810336e-15, n: 410}
drawbar_pull_n: {mean: 0.3729355658, std: 0.324249524, n: 410}
ground_fx_n: {mean: 0.3729355658, std: 0.324249524, n: 410}
normal_load_n: {mean: 2.944334478, std: 0.4788243692, n: 410}
driving_torque_nm: {mean: 0.01358262009, std: 0.005085907338, n: 410}
ground_torque_nm: {mean: 0.01358262009, std: 0.005085907338, n: 410}
contacts: {mean: 6.733643132, std: 2.182949721, n: 410}
entry_angle_rad: {mean: 0.3786947557, std: 0.1301502815, n: 410}
exit_angle_rad: {mean: 0.1350276057, std: 0.1268437753, n: 410}
patch_length_m: {mean: 0.00750262117, std: 0.002705965656, n: 410}
wall_seconds: 466.8321217
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9689332039, bullet: 0.009842896994, exchange: 0.0006224367701}
