# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0.7
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.0009428926969
sinkage_m: {mean: -0.001009062476, std: 3.90019421e-05, n: 21}
slip: {mean: 0.7, std: 2.275280135e-16, n: 21}
drawbar_pull_n: {mean: 1.092755183, std: 0.06684403508, n: 21}
ground_fx_n: {mean: 1.092755183, std: 0.06684403508, n: 21}
normal_load_n: {mean: 3.949103491, std: 0.05550932395, n: 21}
driving_torque_nm: {mean: 0.02581487383, std: 0.001488562825, n: 21}
ground_torque_nm: {mean: 0.02581487383, std: 0.001488562825, n: 21}
contacts: {mean: 8, std: 0, n: 21}
entry_angle_rad: {mean: 0.2146606148, std: 0.01213432771, n: 21}
exit_angle_rad: {mean: 0.1800577599, std: 0.01778870389, n: 21}
patch_length_m: {mean: 0.007841205496, std: 0.0001130344172, n: 21}
wall_seconds: 573.6810342
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9888281665, bullet: 0.009744510975, exchange: 0.0009550896811}
