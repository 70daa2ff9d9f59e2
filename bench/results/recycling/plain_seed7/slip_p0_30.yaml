# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed7/bed/bed.yaml
grains: 15948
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
sinkage_m: {mean: -0.0006956651286, std: 0.0004847318308, n: 410}
slip: {mean: 0.3, std: 2.558002657e-15, n: 410}
drawbar_pull_n: {mean: 0.5282488867, std: 0.2734315354, n: 410}
ground_fx_n: {mean: 0.5282488867, std: 0.2734315354, n: 410}
normal_load_n: {mean: 2.953722912, std: 0.3575898122, n: 410}
driving_torque_nm: {mean: 0.01357937863, std: 0.00407013243, n: 410}
ground_torque_nm: {mean: 0.01357937863, std: 0.00407013243, n: 410}
contacts: {mean: 6.085073171, std: 1.611656081, n: 410}
entry_angle_rad: {mean: 0.3117842999, std: 0.08770007903, n: 410}
exit_angle_rad: {mean: 0.1593394956, std: 0.11122201, n: 410}
patch_length_m: {mean: 0.006949159026, std: 0.002204539095, n: 410}
wall_seconds: 624.6532513
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9956530483, bullet: 0.003744959971, exchange: 0.0002587653529}
