# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.003142975656
sinkage_m: {mean: -0.0007520331931, std: 0.000139048248, n: 21}
slip: {mean: -1.057355262e-17, std: 1.309157832e-16, n: 21}
drawbar_pull_n: {mean: 0.4685918903, std: 0.03454148698, n: 21}
ground_fx_n: {mean: 0.4685918903, std: 0.03454148698, n: 21}
normal_load_n: {mean: 3.86889323, std: 0.08164702967, n: 21}
driving_torque_nm: {mean: 0.01492507676, std: 0.0004997927606, n: 21}
ground_torque_nm: {mean: 0.01492507676, std: 0.0004997927606, n: 21}
contacts: {mean: 6.066666667, std: 0.2309401077, n: 21}
entry_angle_rad: {mean: 0.1389667509, std: 0.02993609218, n: 21}
exit_angle_rad: {mean: 0.1202185972, std: 0.02377866416, n: 21}
patch_length_m: {mean: 0.005167091941, std: 0.0006699209205, n: 21}
wall_seconds: 568.6289158
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9907914622, bullet: 0.007973638911, exchange: 0.0004985202161}
