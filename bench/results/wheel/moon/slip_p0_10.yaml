# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0.1
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.002828678091
sinkage_m: {mean: -0.0009339661812, std: 0.0001950584853, n: 21}
slip: {mean: 0.1, std: 6.945829332e-17, n: 21}
drawbar_pull_n: {mean: -0.1284341304, std: 0.06200704643, n: 21}
ground_fx_n: {mean: -0.1284341304, std: 0.06200704643, n: 21}
normal_load_n: {mean: 0.6029829141, std: 0.06192999688, n: 21}
driving_torque_nm: {mean: 0.0001406416396, std: 0.0007055593592, n: 21}
ground_torque_nm: {mean: 0.0001406416396, std: 0.0007055593592, n: 21}
contacts: {mean: 8.871428571, std: 0.9165930706, n: 21}
entry_angle_rad: {mean: 0.5121472265, std: 0.02241303818, n: 21}
exit_angle_rad: {mean: 0.2287170858, std: 0.2020548892, n: 21}
patch_length_m: {mean: 0.01425492903, std: 0.00428295079, n: 21}
wall_seconds: 499.3268816
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9914867727, bullet: 0.007570353957, exchange: 0.0004785206742}
