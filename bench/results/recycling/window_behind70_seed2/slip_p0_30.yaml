# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70/window_seed2/bed/bed.yaml
grains: 6268
recycling:
  shifts: 17
  removed: 9043
  inserted: 8850
  max_grains: 6268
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
sinkage_m: {mean: -2.06922788e-05, std: 0.0005278198273, n: 410}
slip: {mean: 0.3, std: 2.847384434e-15, n: 410}
drawbar_pull_n: {mean: 0.4324589081, std: 0.3423388507, n: 410}
ground_fx_n: {mean: 0.4324589081, std: 0.3423388507, n: 410}
normal_load_n: {mean: 2.938307761, std: 0.4699261866, n: 410}
driving_torque_nm: {mean: 0.01408484447, std: 0.005151329838, n: 410}
ground_torque_nm: {mean: 0.01408484447, std: 0.005151329838, n: 410}
contacts: {mean: 6.820390244, std: 2.156601928, n: 410}
entry_angle_rad: {mean: 0.3735893619, std: 0.1121345951, n: 410}
exit_angle_rad: {mean: 0.1541240417, std: 0.1354329358, n: 410}
patch_length_m: {mean: 0.007722884506, std: 0.002674620614, n: 410}
wall_seconds: 138.0219407
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9697802309, bullet: 0.008107487983, exchange: 0.0003114949824}
