# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0.5
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.01584617753
sinkage_m: {mean: 0.0008914623317, std: 0.0002851513608, n: 40}
slip: {mean: 0.5, std: 1.233438319e-14, n: 40}
drawbar_pull_n: {mean: 3.076080504, std: 0.4837157378, n: 40}
ground_fx_n: {mean: 3.076080504, std: 0.4837157378, n: 40}
normal_load_n: {mean: 9.654334704, std: 0.7127340675, n: 40}
driving_torque_nm: {mean: 0.1569288923, std: 0.0196989981, n: 40}
ground_torque_nm: {mean: 0.1569288923, std: 0.0196989981, n: 40}
contacts: {mean: 20.89283333, std: 4.462857513, n: 40}
entry_angle_rad: {mean: 0.3339046209, std: 0.03873434745, n: 40}
exit_angle_rad: {mean: 0.3042523478, std: 0.1097065826, n: 40}
patch_length_m: {mean: 0.02501597725, std: 0.004808008002, n: 40}
wall_seconds: 681.1414299
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9963648469, bullet: 0.001435567666, exchange: 0.0001112501188}
