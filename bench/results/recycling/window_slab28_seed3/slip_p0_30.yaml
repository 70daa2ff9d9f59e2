# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed3/bed/bed.yaml
grains: 6179
recycling:
  shifts: 8
  removed: 8500
  inserted: 8446
  max_grains: 6179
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
sinkage_m: {mean: -0.0004616671641, std: 0.0006481393753, n: 410}
slip: {mean: 0.3, std: 2.997959049e-15, n: 410}
drawbar_pull_n: {mean: 0.5014520534, std: 0.3051681641, n: 410}
ground_fx_n: {mean: 0.5014520534, std: 0.3051681641, n: 410}
normal_load_n: {mean: 2.947859746, std: 0.4545778688, n: 410}
driving_torque_nm: {mean: 0.01491375115, std: 0.005034813173, n: 410}
ground_torque_nm: {mean: 0.01491375115, std: 0.005034813173, n: 410}
contacts: {mean: 6.104795892, std: 1.770143963, n: 410}
entry_angle_rad: {mean: 0.3557653025, std: 0.1371084377, n: 410}
exit_angle_rad: {mean: 0.1480446458, std: 0.1295508305, n: 410}
patch_length_m: {mean: 0.007372280402, std: 0.002822815534, n: 410}
wall_seconds: 325.9277854
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9720436348, bullet: 0.008265766004, exchange: 0.0005952140312}
