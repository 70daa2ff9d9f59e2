# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.2
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.07656058925
sinkage_m: {mean: 0.001239121065, std: 0.0006378972427, n: 118}
slip: {mean: 0.2, std: 4.178444023e-15, n: 118}
drawbar_pull_n: {mean: 0.09273644479, std: 0.1070554065, n: 118}
ground_fx_n: {mean: 0.09273644479, std: 0.1070554065, n: 118}
normal_load_n: {mean: 1.61928698, std: 0.2174131703, n: 118}
driving_torque_nm: {mean: 0.01781301433, std: 0.004122600842, n: 118}
ground_torque_nm: {mean: 0.01781301433, std: 0.004122600842, n: 118}
contacts: {mean: 19.50898305, std: 3.026495643, n: 118}
entry_angle_rad: {mean: 0.4010347911, std: 0.03242925223, n: 118}
exit_angle_rad: {mean: 0.1119450341, std: 0.07762284756, n: 118}
patch_length_m: {mean: 0.02004708663, std: 0.003246740822, n: 118}
wall_seconds: 1252.459703
simulated_seconds: 1.350125509
shares: {ground_dem: 0.9965225222, bullet: 0.00165884497, exchange: 0.0001926789544}
