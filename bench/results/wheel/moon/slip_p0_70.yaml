# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0.7
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.0009428926969
sinkage_m: {mean: -0.0007956177852, std: 4.460853102e-05, n: 21}
slip: {mean: 0.7, std: 2.275280135e-16, n: 21}
drawbar_pull_n: {mean: 0.1303935106, std: 0.04673052214, n: 21}
ground_fx_n: {mean: 0.1303935106, std: 0.04673052214, n: 21}
normal_load_n: {mean: 0.4844798352, std: 0.08730357974, n: 21}
driving_torque_nm: {mean: 0.001945206466, std: 0.001586341631, n: 21}
ground_torque_nm: {mean: 0.001945206466, std: 0.001586341631, n: 21}
contacts: {mean: 7.657142857, std: 1.38151056, n: 21}
entry_angle_rad: {mean: 0.3891845764, std: 0.1403039112, n: 21}
exit_angle_rad: {mean: 0.3675266164, std: 0.0148096531, n: 21}
patch_length_m: {mean: 0.01470421286, std: 0.002772111863, n: 21}
wall_seconds: 455.2452479
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9902970318, bullet: 0.008603510166, exchange: 0.0002369239493}
