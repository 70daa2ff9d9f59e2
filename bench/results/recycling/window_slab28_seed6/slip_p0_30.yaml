# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed6/bed/bed.yaml
grains: 6267
recycling:
  shifts: 8
  removed: 8613
  inserted: 8570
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
sinkage_m: {mean: -0.0002118521, std: 0.0007420273397, n: 410}
slip: {mean: 0.3, std: 3.269912242e-15, n: 410}
drawbar_pull_n: {mean: 0.4779105647, std: 0.3139544495, n: 410}
ground_fx_n: {mean: 0.4779105647, std: 0.3139544495, n: 410}
normal_load_n: {mean: 2.938979948, std: 0.474487195, n: 410}
driving_torque_nm: {mean: 0.01558378378, std: 0.006006046022, n: 410}
ground_torque_nm: {mean: 0.01558378378, std: 0.006006046022, n: 410}
contacts: {mean: 7.607121951, std: 1.803763523, n: 410}
entry_angle_rad: {mean: 0.4046426481, std: 0.1122785648, n: 410}
exit_angle_rad: {mean: 0.1588366459, std: 0.1356072877, n: 410}
patch_length_m: {mean: 0.008220280683, std: 0.002595042322, n: 410}
wall_seconds: 363.3481625
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9744855534, bullet: 0.008619230691, exchange: 0.0005362450402}
