# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed11/bed/bed.yaml
grains: 15918
gravity_m_s2: 9.81
set_slip: 0.3
normal_load_set_n: 2.943
wheel_radius_m: 0.015
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 8
coupling_period_s: 0.0002
window_s: [1.53, 3.63]
travel_m: 0.2937196916
sinkage_m: {mean: -0.0005210702457, std: 0.0007260452487, n: 410}
slip: {mean: 0.3, std: 2.911769448e-15, n: 410}
drawbar_pull_n: {mean: 0.4779818918, std: 0.3289817969, n: 410}
ground_fx_n: {mean: 0.4779818918, std: 0.3289817969, n: 410}
normal_load_n: {mean: 2.938803768, std: 0.4493232345, n: 410}
driving_torque_nm: {mean: 0.01370282391, std: 0.005205857341, n: 410}
ground_torque_nm: {mean: 0.01370282391, std: 0.005205857341, n: 410}
contacts: {mean: 6.956518614, std: 2.239467319, n: 410}
entry_angle_rad: {mean: 0.3346540736, std: 0.1080971479, n: 410}
exit_angle_rad: {mean: 0.1568328098, std: 0.1341296669, n: 410}
patch_length_m: {mean: 0.007216943504, std: 0.002618264551, n: 410}
wall_seconds: 613.9116834
simulated_seconds: 3.63001379
shares: {ground_dem: 0.995893913, bullet: 0.00351123662, exchange: 0.0002652231997}
