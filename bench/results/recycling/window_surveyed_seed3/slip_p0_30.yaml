# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_v2/window_seed3/bed/bed.yaml
grains: 5234
recycling: {shifts: 19, removed: 9906, inserted: 9629, max_grains: 5234}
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
sinkage_m: {mean: 7.499228645e-05, std: 0.0005784626257, n: 410}
slip: {mean: 0.3, std: 2.712703243e-15, n: 410}
drawbar_pull_n: {mean: 0.3578004385, std: 0.2502703897, n: 410}
ground_fx_n: {mean: 0.3578004385, std: 0.2502703897, n: 410}
normal_load_n: {mean: 2.940946001, std: 0.4544316909, n: 410}
driving_torque_nm: {mean: 0.01352709877, std: 0.004772685119, n: 410}
ground_torque_nm: {mean: 0.01352709877, std: 0.004772685119, n: 410}
contacts: {mean: 6.940780488, std: 1.800794548, n: 410}
entry_angle_rad: {mean: 0.3649821206, std: 0.1115622321, n: 410}
exit_angle_rad: {mean: 0.1333077276, std: 0.1201211684, n: 410}
patch_length_m: {mean: 0.007301625053, std: 0.002542287658, n: 410}
wall_seconds: 201.5541386
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9645938912, bullet: 0.01191687376, exchange: 0.0008442532919}
