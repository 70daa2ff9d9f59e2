# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed6/bed/bed.yaml
grains: 5285
recycling:
  shifts: 19
  removed: 10120
  inserted: 10034
  max_grains: 5285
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
sinkage_m: {mean: -0.0002065041826, std: 0.0005398444883, n: 410}
slip: {mean: 0.3, std: 2.858114943e-15, n: 410}
drawbar_pull_n: {mean: 0.3499914461, std: 0.3330817646, n: 410}
ground_fx_n: {mean: 0.3499914461, std: 0.3330817646, n: 410}
normal_load_n: {mean: 2.94479841, std: 0.5544033561, n: 410}
driving_torque_nm: {mean: 0.01380970172, std: 0.004944840115, n: 410}
ground_torque_nm: {mean: 0.01380970172, std: 0.004944840115, n: 410}
contacts: {mean: 7.436487805, std: 2.280610598, n: 410}
entry_angle_rad: {mean: 0.3975659419, std: 0.1085964734, n: 410}
exit_angle_rad: {mean: 0.1387179651, std: 0.1186849477, n: 410}
patch_length_m: {mean: 0.00783214272, std: 0.002402318825, n: 410}
wall_seconds: 153.6961375
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9659185859, bullet: 0.01033609162, exchange: 0.0005775441819}
