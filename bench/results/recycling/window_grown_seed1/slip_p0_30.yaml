# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/window_seed1/bed/bed.yaml
grains: 5304
recycling: {shifts: 19, removed: 9990, inserted: 9672, max_grains: 5304}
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
sinkage_m: {mean: 0.0005874294355, std: 0.0006081899692, n: 410}
slip: {mean: 0.3, std: 3.218322019e-15, n: 410}
drawbar_pull_n: {mean: 0.2042334421, std: 0.3205244844, n: 410}
ground_fx_n: {mean: 0.2042334421, std: 0.3205244844, n: 410}
normal_load_n: {mean: 2.932589377, std: 0.5343357837, n: 410}
driving_torque_nm: {mean: 0.01364024801, std: 0.005700108579, n: 410}
ground_torque_nm: {mean: 0.01364024801, std: 0.005700108579, n: 410}
contacts: {mean: 7.506120668, std: 2.487165601, n: 410}
entry_angle_rad: {mean: 0.4480260757, std: 0.124621562, n: 410}
exit_angle_rad: {mean: 0.130952251, std: 0.1378071062, n: 410}
patch_length_m: {mean: 0.008386262699, std: 0.002871032656, n: 410}
wall_seconds: 245.5650246
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9694613631, bullet: 0.01128298338, exchange: 0.0006696463197}
