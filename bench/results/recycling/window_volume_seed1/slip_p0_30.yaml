# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed1/bed/bed.yaml
grains: 6295
recycling:
  shifts: 17
  removed: 9145
  inserted: 9071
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
sinkage_m: {mean: -0.0001555627828, std: 0.0005400341072, n: 410}
slip: {mean: 0.3, std: 2.954927351e-15, n: 410}
drawbar_pull_n: {mean: 0.4712709394, std: 0.3220294934, n: 410}
ground_fx_n: {mean: 0.4712709394, std: 0.3220294934, n: 410}
normal_load_n: {mean: 2.939167158, std: 0.4974669855, n: 410}
driving_torque_nm: {mean: 0.01460747711, std: 0.005346823692, n: 410}
ground_torque_nm: {mean: 0.01460747711, std: 0.005346823692, n: 410}
contacts: {mean: 7.090243902, std: 1.920829191, n: 410}
entry_angle_rad: {mean: 0.3668103387, std: 0.1151849617, n: 410}
exit_angle_rad: {mean: 0.1467867633, std: 0.138434955, n: 410}
patch_length_m: {mean: 0.007515047772, std: 0.002623815605, n: 410}
wall_seconds: 201.284127
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9690922912, bullet: 0.008540602008, exchange: 0.000460012299}
