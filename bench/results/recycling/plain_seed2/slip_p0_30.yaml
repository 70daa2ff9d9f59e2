# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/plain_seed2/bed/bed.yaml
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
sinkage_m: {mean: -0.0005482894071, std: 0.0006419325916, n: 410}
slip: {mean: 0.3, std: 2.706096148e-15, n: 410}
drawbar_pull_n: {mean: 0.5109180225, std: 0.3074595278, n: 410}
ground_fx_n: {mean: 0.5109180225, std: 0.3074595278, n: 410}
normal_load_n: {mean: 2.953920797, std: 0.4337027611, n: 410}
driving_torque_nm: {mean: 0.01424651208, std: 0.00462425972, n: 410}
ground_torque_nm: {mean: 0.01424651208, std: 0.00462425972, n: 410}
contacts: {mean: 6.378618742, std: 1.891949783, n: 410}
entry_angle_rad: {mean: 0.3214969368, std: 0.110502327, n: 410}
exit_angle_rad: {mean: 0.1407016214, std: 0.1172891475, n: 410}
patch_length_m: {mean: 0.006802040239, std: 0.00231189788, n: 410}
wall_seconds: 4134.759107
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9952729301, bullet: 0.003939847019, exchange: 0.0004640186437}
