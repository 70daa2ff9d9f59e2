# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/window_seed1/bed/bed.yaml
grains: 5304
recycling: {shifts: 19, removed: 9578, inserted: 8987, max_grains: 5304}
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
sinkage_m: {mean: 0.002187704565, std: 0.0005498905551, n: 410}
slip: {mean: 0.3, std: 2.848789118e-15, n: 410}
drawbar_pull_n: {mean: -0.007644111466, std: 0.2726130519, n: 410}
ground_fx_n: {mean: -0.007644111466, std: 0.2726130519, n: 410}
normal_load_n: {mean: 2.947350123, std: 0.5342952194, n: 410}
driving_torque_nm: {mean: 0.01419804593, std: 0.00466932056, n: 410}
ground_torque_nm: {mean: 0.01419804593, std: 0.00466932056, n: 410}
contacts: {mean: 10.86010783, std: 2.279278023, n: 410}
entry_angle_rad: {mean: 0.6282278197, std: 0.1039376023, n: 410}
exit_angle_rad: {mean: 0.1434748597, std: 0.1455213376, n: 410}
patch_length_m: {mean: 0.01087530534, std: 0.002479939799, n: 410}
wall_seconds: 236.1845698
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9849198542, bullet: 0.01242833225, exchange: 0.0005948827739}
