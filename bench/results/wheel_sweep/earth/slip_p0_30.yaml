# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0.3
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.02218464854
sinkage_m: {mean: 0.0001268716875, std: 0.0004274432007, n: 40}
slip: {mean: 0.3, std: 1.435485225e-14, n: 40}
drawbar_pull_n: {mean: 2.02362703, std: 0.4799159915, n: 40}
ground_fx_n: {mean: 2.02362703, std: 0.4799159915, n: 40}
normal_load_n: {mean: 9.729815802, std: 0.577190232, n: 40}
driving_torque_nm: {mean: 0.1182588216, std: 0.01602898031, n: 40}
ground_torque_nm: {mean: 0.1182588216, std: 0.01602898031, n: 40}
contacts: {mean: 19.8765, std: 1.396492952, n: 40}
entry_angle_rad: {mean: 0.2966266848, std: 0.03223482351, n: 40}
exit_angle_rad: {mean: 0.2239512243, std: 0.02771801865, n: 40}
patch_length_m: {mean: 0.02056601817, std: 0.001683706273, n: 40}
wall_seconds: 764.7162403
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9965285558, bullet: 0.001316630942, exchange: 0.0001783884895}
