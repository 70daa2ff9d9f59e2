# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed7/bed/bed.yaml
grains: 6247
recycling:
  shifts: 8
  removed: 8562
  inserted: 8496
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
sinkage_m: {mean: -0.0003395962775, std: 0.0006270737127, n: 410}
slip: {mean: 0.3, std: 2.841612935e-15, n: 410}
drawbar_pull_n: {mean: 0.4275505367, std: 0.3540988459, n: 410}
ground_fx_n: {mean: 0.4275505367, std: 0.3540988459, n: 410}
normal_load_n: {mean: 2.940199444, std: 0.4893885601, n: 410}
driving_torque_nm: {mean: 0.01425300663, std: 0.005225669448, n: 410}
ground_torque_nm: {mean: 0.01425300663, std: 0.005225669448, n: 410}
contacts: {mean: 6.705894737, std: 1.919075062, n: 410}
entry_angle_rad: {mean: 0.353978034, std: 0.1036252183, n: 410}
exit_angle_rad: {mean: 0.1359941682, std: 0.1343434762, n: 410}
patch_length_m: {mean: 0.007187026851, std: 0.002639161587, n: 410}
wall_seconds: 380.9450819
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9729588539, bullet: 0.008965672433, exchange: 0.0006202674565}
