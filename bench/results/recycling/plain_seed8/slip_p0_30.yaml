# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed8/bed/bed.yaml
grains: 15976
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
sinkage_m: {mean: -0.0005184174095, std: 0.0005412302513, n: 410}
slip: {mean: 0.3, std: 2.880112675e-15, n: 410}
drawbar_pull_n: {mean: 0.4786585437, std: 0.3598411026, n: 410}
ground_fx_n: {mean: 0.4786585437, std: 0.3598411026, n: 410}
normal_load_n: {mean: 2.936098394, std: 0.4588607836, n: 410}
driving_torque_nm: {mean: 0.01376097367, std: 0.005028805681, n: 410}
ground_torque_nm: {mean: 0.01376097367, std: 0.005028805681, n: 410}
contacts: {mean: 6.90604878, std: 1.986222594, n: 410}
entry_angle_rad: {mean: 0.3409772238, std: 0.1161561499, n: 410}
exit_angle_rad: {mean: 0.1665455005, std: 0.1194253618, n: 410}
patch_length_m: {mean: 0.007454488306, std: 0.002475199088, n: 410}
wall_seconds: 606.9467091
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9959021892, bullet: 0.003501195217, exchange: 0.0002518167834}
