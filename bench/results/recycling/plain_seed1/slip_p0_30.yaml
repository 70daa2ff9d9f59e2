# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/plain_seed1/bed/bed.yaml
grains: 16019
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
sinkage_m: {mean: -0.0006920296274, std: 0.0007001753233, n: 410}
slip: {mean: 0.3, std: 2.697845245e-15, n: 410}
drawbar_pull_n: {mean: 0.4686770658, std: 0.3067812069, n: 410}
ground_fx_n: {mean: 0.4686770658, std: 0.3067812069, n: 410}
normal_load_n: {mean: 2.942698557, std: 0.3897828436, n: 410}
driving_torque_nm: {mean: 0.01332346989, std: 0.004686701698, n: 410}
ground_torque_nm: {mean: 0.01332346989, std: 0.004686701698, n: 410}
contacts: {mean: 6.397268293, std: 1.980940073, n: 410}
entry_angle_rad: {mean: 0.3228409824, std: 0.0992957449, n: 410}
exit_angle_rad: {mean: 0.1583063167, std: 0.1252363183, n: 410}
patch_length_m: {mean: 0.007078336277, std: 0.00236130691, n: 410}
wall_seconds: 1889.55527
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9949388656, bullet: 0.004463405924, exchange: 0.0003168074845}
