# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.1
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.75, 1.35]
travel_m: 0.08613066291
sinkage_m: {mean: 0.0007647748937, std: 0.0005939621659, n: 118}
slip: {mean: 0.1, std: 4.613208265e-15, n: 118}
drawbar_pull_n: {mean: -0.05352422963, std: 0.13110142, n: 118}
ground_fx_n: {mean: -0.05352422963, std: 0.13110142, n: 118}
normal_load_n: {mean: 1.623836152, std: 0.2256580045, n: 118}
driving_torque_nm: {mean: 0.0109293246, std: 0.003993740878, n: 118}
ground_torque_nm: {mean: 0.0109293246, std: 0.003993740878, n: 118}
contacts: {mean: 20.13898305, std: 2.181511822, n: 118}
entry_angle_rad: {mean: 0.4022493694, std: 0.04542314108, n: 118}
exit_angle_rad: {mean: 0.06037659385, std: 0.0530206294, n: 118}
patch_length_m: {mean: 0.01805200123, std: 0.003191872253, n: 118}
wall_seconds: 472.6514655
simulated_seconds: 1.350125509
shares: {ground_dem: 0.9963260263, bullet: 0.001991977556, exchange: 9.522036064e-05}
