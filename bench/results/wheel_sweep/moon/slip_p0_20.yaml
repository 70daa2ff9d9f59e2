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
window_s: [0.35, 0.55]
travel_m: 0.02535388404
sinkage_m: {mean: 0.0006060690463, std: 0.0001291057738, n: 40}
slip: {mean: 0.2, std: 4.850504844e-15, n: 40}
drawbar_pull_n: {mean: 0.1225227988, std: 0.09413944365, n: 40}
ground_fx_n: {mean: 0.1225227988, std: 0.09413944365, n: 40}
normal_load_n: {mean: 1.581082076, std: 0.2951040197, n: 40}
driving_torque_nm: {mean: 0.01364002724, std: 0.004903922637, n: 40}
ground_torque_nm: {mean: 0.01364002724, std: 0.004903922637, n: 40}
contacts: {mean: 19.592, std: 3.344422989, n: 40}
entry_angle_rad: {mean: 0.3289432685, std: 0.04691624752, n: 40}
exit_angle_rad: {mean: 0.1267762568, std: 0.05019808763, n: 40}
patch_length_m: {mean: 0.01795898388, std: 0.003261272594, n: 40}
wall_seconds: 736.2477579
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9964000048, bullet: 0.001488157866, exchange: 0.0001522770967}
