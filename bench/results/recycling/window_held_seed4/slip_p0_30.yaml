# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed4/bed/bed.yaml
grains: 6245
recycling:
  shifts: 17
  removed: 9034
  inserted: 8877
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
sinkage_m: {mean: -0.0003943136905, std: 0.0005301657069, n: 410}
slip: {mean: 0.3, std: 2.593129181e-15, n: 410}
drawbar_pull_n: {mean: 0.4397450834, std: 0.3298418046, n: 410}
ground_fx_n: {mean: 0.4397450834, std: 0.3298418046, n: 410}
normal_load_n: {mean: 2.940325937, std: 0.4660613115, n: 410}
driving_torque_nm: {mean: 0.01334094588, std: 0.004398644885, n: 410}
ground_torque_nm: {mean: 0.01334094588, std: 0.004398644885, n: 410}
contacts: {mean: 6.352451861, std: 1.995866746, n: 410}
entry_angle_rad: {mean: 0.3426972509, std: 0.1268779845, n: 410}
exit_angle_rad: {mean: 0.1438171442, std: 0.1408151876, n: 410}
patch_length_m: {mean: 0.007132168894, std: 0.002939285286, n: 410}
wall_seconds: 327.2772815
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9706244114, bullet: 0.008836633814, exchange: 0.0006782600949}
