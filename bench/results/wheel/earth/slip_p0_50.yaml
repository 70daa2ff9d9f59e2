# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0.5
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.001571487828
sinkage_m: {mean: -0.001082971612, std: 3.285613023e-05, n: 21}
slip: {mean: 0.5, std: 6.080941944e-17, n: 21}
drawbar_pull_n: {mean: 1.309437984, std: 0.03254011782, n: 21}
ground_fx_n: {mean: 1.309437984, std: 0.03254011782, n: 21}
normal_load_n: {mean: 3.95155692, std: 0.05384038697, n: 21}
driving_torque_nm: {mean: 0.02946579235, std: 0.001278966484, n: 21}
ground_torque_nm: {mean: 0.02946579235, std: 0.001278966484, n: 21}
contacts: {mean: 8, std: 0, n: 21}
entry_angle_rad: {mean: 0.1912513193, std: 0.01028304694, n: 21}
exit_angle_rad: {mean: 0.1817928149, std: 0.01763836094, n: 21}
patch_length_m: {mean: 0.007416889012, std: 0.0001657192397, n: 21}
wall_seconds: 480.7062017
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9915327422, bullet: 0.006890171262, exchange: 0.0002598690231}
