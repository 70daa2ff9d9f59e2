# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed4/bed/bed.yaml
grains: 6245
recycling:
  shifts: 8
  removed: 8545
  inserted: 8460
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
sinkage_m: {mean: -0.0003738021332, std: 0.0004828006451, n: 410}
slip: {mean: 0.3, std: 2.852040247e-15, n: 410}
drawbar_pull_n: {mean: 0.4884668804, std: 0.3448258348, n: 410}
ground_fx_n: {mean: 0.4884668804, std: 0.3448258348, n: 410}
normal_load_n: {mean: 2.942971806, std: 0.4370624982, n: 410}
driving_torque_nm: {mean: 0.01370007132, std: 0.004897637745, n: 410}
ground_torque_nm: {mean: 0.01370007132, std: 0.004897637745, n: 410}
contacts: {mean: 6.604323492, std: 2.079893828, n: 410}
entry_angle_rad: {mean: 0.3285306773, std: 0.1067229496, n: 410}
exit_angle_rad: {mean: 0.148261204, std: 0.1254129293, n: 410}
patch_length_m: {mean: 0.007008487204, std: 0.002542023028, n: 410}
wall_seconds: 327.1085747
simulated_seconds: 3.63001379
shares: {ground_dem: 0.971206983, bullet: 0.008751486013, exchange: 0.0005322742125}
