# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed4/bed/bed.yaml
grains: 5294
recycling:
  shifts: 19
  removed: 10073
  inserted: 9912
  max_grains: 5294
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
sinkage_m: {mean: 0.0006138736969, std: 0.0004711752097, n: 410}
slip: {mean: 0.3, std: 2.698121706e-15, n: 410}
drawbar_pull_n: {mean: 0.2484351788, std: 0.3290690334, n: 410}
ground_fx_n: {mean: 0.2484351788, std: 0.3290690334, n: 410}
normal_load_n: {mean: 2.945716944, std: 0.5120251889, n: 410}
driving_torque_nm: {mean: 0.0131338199, std: 0.004609177699, n: 410}
ground_torque_nm: {mean: 0.0131338199, std: 0.004609177699, n: 410}
contacts: {mean: 7.191835687, std: 1.846586621, n: 410}
entry_angle_rad: {mean: 0.414858588, std: 0.1141570038, n: 410}
exit_angle_rad: {mean: 0.1333088184, std: 0.1318052611, n: 410}
patch_length_m: {mean: 0.007980134341, std: 0.002403196927, n: 410}
wall_seconds: 142.6102488
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9637199804, bullet: 0.01089981388, exchange: 0.0006041974032}
