# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed2/bed/bed.yaml
grains: 6268
recycling:
  shifts: 17
  removed: 9101
  inserted: 8892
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
sinkage_m: {mean: -0.0002524053796, std: 0.000389454528, n: 410}
slip: {mean: 0.3, std: 2.639812087e-15, n: 410}
drawbar_pull_n: {mean: 0.4785574331, std: 0.3469796226, n: 410}
ground_fx_n: {mean: 0.4785574331, std: 0.3469796226, n: 410}
normal_load_n: {mean: 2.93725289, std: 0.3694692345, n: 410}
driving_torque_nm: {mean: 0.01402169176, std: 0.004483649789, n: 410}
ground_torque_nm: {mean: 0.01402169176, std: 0.004483649789, n: 410}
contacts: {mean: 7.186274711, std: 1.999664041, n: 410}
entry_angle_rad: {mean: 0.3573016202, std: 0.09929816193, n: 410}
exit_angle_rad: {mean: 0.1348253833, std: 0.1155145038, n: 410}
patch_length_m: {mean: 0.007224135677, std: 0.002292699709, n: 410}
wall_seconds: 433.7058867
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9714350452, bullet: 0.009685355385, exchange: 0.0005516088445}
