# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed1/bed/bed.yaml
grains: 5304
recycling:
  shifts: 19
  removed: 10070
  inserted: 9882
  max_grains: 5304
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
sinkage_m: {mean: 0.0002433165019, std: 0.0004511517238, n: 410}
slip: {mean: 0.3, std: 3.00414497e-15, n: 410}
drawbar_pull_n: {mean: 0.3617452448, std: 0.312744027, n: 410}
ground_fx_n: {mean: 0.3617452448, std: 0.312744027, n: 410}
normal_load_n: {mean: 2.946601256, std: 0.4512413038, n: 410}
driving_torque_nm: {mean: 0.0137439987, std: 0.005514329253, n: 410}
ground_torque_nm: {mean: 0.0137439987, std: 0.005514329253, n: 410}
contacts: {mean: 7.562290116, std: 2.037548024, n: 410}
entry_angle_rad: {mean: 0.4079038489, std: 0.1063114364, n: 410}
exit_angle_rad: {mean: 0.1396021106, std: 0.1180462207, n: 410}
patch_length_m: {mean: 0.007990038546, std: 0.00233488977, n: 410}
wall_seconds: 116.9598934
simulated_seconds: 3.63001379
shares: {ground_dem: 0.966508156, bullet: 0.009164345232, exchange: 0.0002643977359}
