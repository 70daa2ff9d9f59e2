# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed5/bed/bed.yaml
grains: 6259
recycling:
  shifts: 17
  removed: 9038
  inserted: 8857
  max_grains: 6259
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
sinkage_m: {mean: -0.0003951983503, std: 0.0006257742042, n: 410}
slip: {mean: 0.3, std: 2.63347702e-15, n: 410}
drawbar_pull_n: {mean: 0.3773922827, std: 0.2605110422, n: 410}
ground_fx_n: {mean: 0.3773922827, std: 0.2605110422, n: 410}
normal_load_n: {mean: 2.940157779, std: 0.4525580356, n: 410}
driving_torque_nm: {mean: 0.01405013223, std: 0.004519623082, n: 410}
ground_torque_nm: {mean: 0.01405013223, std: 0.004519623082, n: 410}
contacts: {mean: 7.132, std: 1.752906465, n: 410}
entry_angle_rad: {mean: 0.4067929499, std: 0.09916473638, n: 410}
exit_angle_rad: {mean: 0.1566781083, std: 0.1221433831, n: 410}
patch_length_m: {mean: 0.008227472628, std: 0.002253676151, n: 410}
wall_seconds: 309.952106
simulated_seconds: 3.63001379
shares: {ground_dem: 0.97035144, bullet: 0.009067399275, exchange: 0.0005912519369}
