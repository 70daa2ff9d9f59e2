# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed10/bed/bed.yaml
grains: 15936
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
sinkage_m: {mean: -0.0003686835381, std: 0.0004816994653, n: 410}
slip: {mean: 0.3, std: 2.849466081e-15, n: 410}
drawbar_pull_n: {mean: 0.4053671382, std: 0.3198528322, n: 410}
ground_fx_n: {mean: 0.4053671382, std: 0.3198528322, n: 410}
normal_load_n: {mean: 2.939092684, std: 0.4923760227, n: 410}
driving_torque_nm: {mean: 0.01367642205, std: 0.005028275169, n: 410}
ground_torque_nm: {mean: 0.01367642205, std: 0.005028275169, n: 410}
contacts: {mean: 6.859471117, std: 2.203454734, n: 410}
entry_angle_rad: {mean: 0.3613909502, std: 0.1133312725, n: 410}
exit_angle_rad: {mean: 0.1398255264, std: 0.1298837812, n: 410}
patch_length_m: {mean: 0.007344167898, std: 0.002603675245, n: 410}
wall_seconds: 541.5269612
simulated_seconds: 3.63001379
shares: {ground_dem: 0.995824815, bullet: 0.003573277779, exchange: 0.0002536612151}
