# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0.3
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.00220008296
sinkage_m: {mean: -0.001039168016, std: 0.0001619359514, n: 21}
slip: {mean: 0.3, std: 1.08211155e-16, n: 21}
drawbar_pull_n: {mean: -0.02204652468, std: 0.04211422938, n: 21}
ground_fx_n: {mean: -0.02204652468, std: 0.04211422938, n: 21}
normal_load_n: {mean: 0.5156226683, std: 0.06864139721, n: 21}
driving_torque_nm: {mean: 0.00077046598, std: 0.0004272864808, n: 21}
ground_torque_nm: {mean: 0.00077046598, std: 0.0004272864808, n: 21}
contacts: {mean: 9.541269841, std: 0.7144465427, n: 21}
entry_angle_rad: {mean: 0.5282175248, std: 0.02357516889, n: 21}
exit_angle_rad: {mean: 0.3768316365, std: 0.01307137967, n: 21}
patch_length_m: {mean: 0.01743614647, std: 0.0003075120861, n: 21}
wall_seconds: 773.7352058
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9856983753, bullet: 0.01303219372, exchange: 0.0003486719991}
