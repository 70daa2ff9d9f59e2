# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.003142975656
sinkage_m: {mean: -0.0008794184004, std: 0.0001985986138, n: 21}
slip: {mean: -1.057355262e-17, std: 1.309157832e-16, n: 21}
drawbar_pull_n: {mean: -0.1668205237, std: 0.05426800992, n: 21}
ground_fx_n: {mean: -0.1668205237, std: 0.05426800992, n: 21}
normal_load_n: {mean: 0.6309604656, std: 0.1031368275, n: 21}
driving_torque_nm: {mean: -0.0001083657614, std: 0.0008070499747, n: 21}
ground_torque_nm: {mean: -0.0001083657614, std: 0.0008070499747, n: 21}
contacts: {mean: 9.031746032, std: 1.10747341, n: 21}
entry_angle_rad: {mean: 0.5136405028, std: 0.02153887114, n: 21}
exit_angle_rad: {mean: 0.1957268852, std: 0.1708571673, n: 21}
patch_length_m: {mean: 0.01365378668, std: 0.003628884098, n: 21}
wall_seconds: 499.8000067
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9880927489, bullet: 0.01087585502, exchange: 0.000544320651}
