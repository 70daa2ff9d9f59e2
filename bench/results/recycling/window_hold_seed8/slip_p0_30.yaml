# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed8/bed/bed.yaml
grains: 6254
recycling:
  shifts: 17
  removed: 9124
  inserted: 9078
  max_grains: 6254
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
sinkage_m: {mean: -0.0004396083775, std: 0.0007189367601, n: 410}
slip: {mean: 0.3, std: 2.798651304e-15, n: 410}
drawbar_pull_n: {mean: 0.5317397213, std: 0.2938598509, n: 410}
ground_fx_n: {mean: 0.5317397213, std: 0.2938598509, n: 410}
normal_load_n: {mean: 2.944455848, std: 0.4827495285, n: 410}
driving_torque_nm: {mean: 0.01490529709, std: 0.004922875501, n: 410}
ground_torque_nm: {mean: 0.01490529709, std: 0.004922875501, n: 410}
contacts: {mean: 6.931219512, std: 1.843142574, n: 410}
entry_angle_rad: {mean: 0.359984547, std: 0.107150792, n: 410}
exit_angle_rad: {mean: 0.1464973082, std: 0.1290004563, n: 410}
patch_length_m: {mean: 0.007427094927, std: 0.002615307578, n: 410}
wall_seconds: 183.090832
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9690491905, bullet: 0.009163105323, exchange: 0.0004992982391}
