# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed11/bed/bed.yaml
grains: 6220
recycling:
  shifts: 8
  removed: 8524
  inserted: 8428
  max_grains: 6220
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
sinkage_m: {mean: -0.0005067023791, std: 0.0006171011876, n: 410}
slip: {mean: 0.3, std: 3.164260627e-15, n: 410}
drawbar_pull_n: {mean: 0.5548459371, std: 0.319671714, n: 410}
ground_fx_n: {mean: 0.5548459371, std: 0.319671714, n: 410}
normal_load_n: {mean: 2.946177666, std: 0.4225949052, n: 410}
driving_torque_nm: {mean: 0.0148245566, std: 0.005890063094, n: 410}
ground_torque_nm: {mean: 0.0148245566, std: 0.005890063094, n: 410}
contacts: {mean: 6.736585366, std: 2.107315016, n: 410}
entry_angle_rad: {mean: 0.3438188546, std: 0.116292262, n: 410}
exit_angle_rad: {mean: 0.15768488, std: 0.1236687091, n: 410}
patch_length_m: {mean: 0.007361382245, std: 0.00259117589, n: 410}
wall_seconds: 313.0303192
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9743505981, bullet: 0.008798466396, exchange: 0.0005801535119}
