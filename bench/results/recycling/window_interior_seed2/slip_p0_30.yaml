# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed2/bed/bed.yaml
grains: 5321
recycling:
  shifts: 19
  removed: 10166
  inserted: 10046
  max_grains: 5321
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
sinkage_m: {mean: -0.000262561087, std: 0.0004710742871, n: 410}
slip: {mean: 0.3, std: 3.104923785e-15, n: 410}
drawbar_pull_n: {mean: 0.3937328627, std: 0.3294287768, n: 410}
ground_fx_n: {mean: 0.3937328627, std: 0.3294287768, n: 410}
normal_load_n: {mean: 2.940368991, std: 0.5356974558, n: 410}
driving_torque_nm: {mean: 0.01421976549, std: 0.005693496915, n: 410}
ground_torque_nm: {mean: 0.01421976549, std: 0.005693496915, n: 410}
contacts: {mean: 6.210849807, std: 1.92396904, n: 410}
entry_angle_rad: {mean: 0.3706285575, std: 0.1175203316, n: 410}
exit_angle_rad: {mean: 0.1368649713, std: 0.1276422502, n: 410}
patch_length_m: {mean: 0.007427376432, std: 0.00269685163, n: 410}
wall_seconds: 119.9801181
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9670047413, bullet: 0.008496057283, exchange: 0.0002127196356}
