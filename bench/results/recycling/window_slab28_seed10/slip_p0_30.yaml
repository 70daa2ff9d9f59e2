# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed10/bed/bed.yaml
grains: 6272
recycling:
  shifts: 8
  removed: 8607
  inserted: 8594
  max_grains: 6272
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
sinkage_m: {mean: -0.0002276174219, std: 0.0007749467876, n: 410}
slip: {mean: 0.3, std: 2.630823598e-15, n: 410}
drawbar_pull_n: {mean: 0.5513252637, std: 0.3084758743, n: 410}
ground_fx_n: {mean: 0.5513252637, std: 0.3084758743, n: 410}
normal_load_n: {mean: 2.951110449, std: 0.4028010768, n: 410}
driving_torque_nm: {mean: 0.01456300657, std: 0.004714597383, n: 410}
ground_torque_nm: {mean: 0.01456300657, std: 0.004714597383, n: 410}
contacts: {mean: 6.900225931, std: 1.822606445, n: 410}
entry_angle_rad: {mean: 0.355266434, std: 0.09591429388, n: 410}
exit_angle_rad: {mean: 0.1624766006, std: 0.1336702482, n: 410}
patch_length_m: {mean: 0.00759987564, std: 0.002395623821, n: 410}
wall_seconds: 295.206439
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9733518405, bullet: 0.008997987949, exchange: 0.0005120663001}
