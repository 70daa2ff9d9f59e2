# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed11/bed/bed.yaml
grains: 6220
recycling:
  shifts: 17
  removed: 9097
  inserted: 9078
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
sinkage_m: {mean: -0.0005962405884, std: 0.0004015034996, n: 410}
slip: {mean: 0.3, std: 2.92114181e-15, n: 410}
drawbar_pull_n: {mean: 0.3159779215, std: 0.3449375081, n: 410}
ground_fx_n: {mean: 0.3159779215, std: 0.3449375081, n: 410}
normal_load_n: {mean: 2.941094004, std: 0.4338212873, n: 410}
driving_torque_nm: {mean: 0.01229580224, std: 0.004968667467, n: 410}
ground_torque_nm: {mean: 0.01229580224, std: 0.004968667467, n: 410}
contacts: {mean: 6.649663671, std: 2.153568944, n: 410}
entry_angle_rad: {mean: 0.3710979702, std: 0.128781489, n: 410}
exit_angle_rad: {mean: 0.1362827654, std: 0.1201794401, n: 410}
patch_length_m: {mean: 0.007418167127, std: 0.002702045718, n: 410}
wall_seconds: 179.5129439
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9686644269, bullet: 0.009314957222, exchange: 0.0004971894899}
