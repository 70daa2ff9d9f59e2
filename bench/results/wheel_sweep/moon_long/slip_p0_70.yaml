# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.7
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.02871022097
sinkage_m: {mean: 0.004579884151, std: 0.0002598224557, n: 118}
slip: {mean: 0.7, std: 2.644214389e-15, n: 118}
drawbar_pull_n: {mean: 0.1524933048, std: 0.1138831203, n: 118}
ground_fx_n: {mean: 0.1524933048, std: 0.1138831203, n: 118}
normal_load_n: {mean: 1.591212279, std: 0.3215158956, n: 118}
driving_torque_nm: {mean: 0.02222737163, std: 0.005773135624, n: 118}
ground_torque_nm: {mean: 0.02222737163, std: 0.005773135624, n: 118}
contacts: {mean: 19.12067797, std: 3.175435559, n: 118}
entry_angle_rad: {mean: 0.5336284537, std: 0.05996996624, n: 118}
exit_angle_rad: {mean: 0.2286966785, std: 0.1195489918, n: 118}
patch_length_m: {mean: 0.02927453133, std: 0.00511078397, n: 118}
wall_seconds: 552.9311602
simulated_seconds: 1.350125509
shares: {ground_dem: 0.9970722532, bullet: 0.001512015898, exchange: 9.099806924e-05}
