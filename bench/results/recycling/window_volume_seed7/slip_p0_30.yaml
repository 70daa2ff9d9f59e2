# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed7/bed/bed.yaml
grains: 6247
recycling:
  shifts: 17
  removed: 9052
  inserted: 8902
  max_grains: 6247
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
sinkage_m: {mean: -6.757307118e-05, std: 0.0005259689921, n: 410}
slip: {mean: 0.3, std: 2.94696664e-15, n: 410}
drawbar_pull_n: {mean: 0.5669850598, std: 0.3704564437, n: 410}
ground_fx_n: {mean: 0.5669850598, std: 0.3704564437, n: 410}
normal_load_n: {mean: 2.934357664, std: 0.4505606248, n: 410}
driving_torque_nm: {mean: 0.01501848455, std: 0.005321545261, n: 410}
ground_torque_nm: {mean: 0.01501848455, std: 0.005321545261, n: 410}
contacts: {mean: 6.286993582, std: 1.800331273, n: 410}
entry_angle_rad: {mean: 0.3488795094, std: 0.1049949828, n: 410}
exit_angle_rad: {mean: 0.1611694613, std: 0.1229051888, n: 410}
patch_length_m: {mean: 0.00748825495, std: 0.002375190653, n: 410}
wall_seconds: 222.8826442
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9688286394, bullet: 0.008794663235, exchange: 0.0004829986846}
