# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed5/bed/bed.yaml
grains: 6259
recycling:
  shifts: 8
  removed: 8586
  inserted: 8560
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
sinkage_m: {mean: -0.0004995590172, std: 0.0005513977982, n: 410}
slip: {mean: 0.3, std: 3.008357855e-15, n: 410}
drawbar_pull_n: {mean: 0.340759206, std: 0.3099040992, n: 410}
ground_fx_n: {mean: 0.340759206, std: 0.3099040992, n: 410}
normal_load_n: {mean: 2.954711932, std: 0.4408099025, n: 410}
driving_torque_nm: {mean: 0.01377019293, std: 0.005342218088, n: 410}
ground_torque_nm: {mean: 0.01377019293, std: 0.005342218088, n: 410}
contacts: {mean: 6.76195122, std: 1.889661513, n: 410}
entry_angle_rad: {mean: 0.3968989079, std: 0.1021788443, n: 410}
exit_angle_rad: {mean: 0.1347213491, std: 0.1128060423, n: 410}
patch_length_m: {mean: 0.007770913149, std: 0.002135191125, n: 410}
wall_seconds: 356.1857171
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9735006047, bullet: 0.008879233102, exchange: 0.0006795296789}
