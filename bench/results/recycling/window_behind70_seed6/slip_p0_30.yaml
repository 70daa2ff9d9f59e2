# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70_b/window_seed6/bed/bed.yaml
grains: 6267
recycling:
  shifts: 17
  removed: 9058
  inserted: 8843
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
sinkage_m: {mean: 0.0001662663758, std: 0.0005173477818, n: 410}
slip: {mean: 0.3, std: 2.633514212e-15, n: 410}
drawbar_pull_n: {mean: 0.4443625132, std: 0.2818976562, n: 410}
ground_fx_n: {mean: 0.4443625132, std: 0.2818976562, n: 410}
normal_load_n: {mean: 2.93959251, std: 0.4314606315, n: 410}
driving_torque_nm: {mean: 0.01394718171, std: 0.004295050973, n: 410}
ground_torque_nm: {mean: 0.01394718171, std: 0.004295050973, n: 410}
contacts: {mean: 7.122618742, std: 2.003534033, n: 410}
entry_angle_rad: {mean: 0.3722584571, std: 0.1068783457, n: 410}
exit_angle_rad: {mean: 0.1478895792, std: 0.1280167798, n: 410}
patch_length_m: {mean: 0.007616436909, std: 0.002627139919, n: 410}
wall_seconds: 134.6102174
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9695029061, bullet: 0.008436491383, exchange: 0.0003100006286}
