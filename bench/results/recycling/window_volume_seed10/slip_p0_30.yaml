# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed10/bed/bed.yaml
grains: 6272
recycling:
  shifts: 17
  removed: 9121
  inserted: 9045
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
sinkage_m: {mean: -0.0004340217719, std: 0.000530157403, n: 410}
slip: {mean: 0.3, std: 2.663078655e-15, n: 410}
drawbar_pull_n: {mean: 0.5386429956, std: 0.2858001662, n: 410}
ground_fx_n: {mean: 0.5386429956, std: 0.2858001662, n: 410}
normal_load_n: {mean: 2.940410246, std: 0.43952274, n: 410}
driving_torque_nm: {mean: 0.01477884398, std: 0.004773751622, n: 410}
ground_torque_nm: {mean: 0.01477884398, std: 0.004773751622, n: 410}
contacts: {mean: 6.943804878, std: 1.744619156, n: 410}
entry_angle_rad: {mean: 0.3639004255, std: 0.09341606958, n: 410}
exit_angle_rad: {mean: 0.1553501667, std: 0.1218925216, n: 410}
patch_length_m: {mean: 0.007618208094, std: 0.002255422525, n: 410}
wall_seconds: 197.2548271
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9676861122, bullet: 0.009423067908, exchange: 0.0005934274701}
