# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed4/bed/bed.yaml
grains: 6245
recycling:
  shifts: 17
  removed: 9062
  inserted: 8983
  max_grains: 6245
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
sinkage_m: {mean: -0.0002391188961, std: 0.0004409545244, n: 410}
slip: {mean: 0.3, std: 2.898387202e-15, n: 410}
drawbar_pull_n: {mean: 0.498354505, std: 0.31921889, n: 410}
ground_fx_n: {mean: 0.498354505, std: 0.31921889, n: 410}
normal_load_n: {mean: 2.942769633, std: 0.5370245404, n: 410}
driving_torque_nm: {mean: 0.01460807094, std: 0.00511325883, n: 410}
ground_torque_nm: {mean: 0.01460807094, std: 0.00511325883, n: 410}
contacts: {mean: 6.786813864, std: 2.096986307, n: 410}
entry_angle_rad: {mean: 0.3636063393, std: 0.1288571552, n: 410}
exit_angle_rad: {mean: 0.1478958829, std: 0.1390356947, n: 410}
patch_length_m: {mean: 0.007480575695, std: 0.002962674223, n: 410}
wall_seconds: 160.9541847
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9666246787, bullet: 0.009688385419, exchange: 0.0004807091108}
