# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0.2
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.002514380525
sinkage_m: {mean: -0.0009927117219, std: 0.000203383364, n: 21}
slip: {mean: 0.2, std: 8.326672685e-17, n: 21}
drawbar_pull_n: {mean: -0.06454126146, std: 0.04968718588, n: 21}
ground_fx_n: {mean: -0.06454126146, std: 0.04968718588, n: 21}
normal_load_n: {mean: 0.5061966037, std: 0.08138781376, n: 21}
driving_torque_nm: {mean: 0.0005617106306, std: 0.0005849844674, n: 21}
ground_torque_nm: {mean: 0.0005617106306, std: 0.0005849844674, n: 21}
contacts: {mean: 9.6, std: 1.034891299, n: 21}
entry_angle_rad: {mean: 0.5193295817, std: 0.02237930927, n: 21}
exit_angle_rad: {mean: 0.397999735, std: 0.01499472754, n: 21}
patch_length_m: {mean: 0.01767426617, std: 0.000274090847, n: 21}
wall_seconds: 802.2635164
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9881464205, bullet: 0.009955356036, exchange: 0.0003407836944}
