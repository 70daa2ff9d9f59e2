# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_plain456/plain_seed6/bed/bed.yaml
grains: 15985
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
sinkage_m: {mean: -0.0004949833905, std: 0.000600200409, n: 410}
slip: {mean: 0.3, std: 2.832208832e-15, n: 410}
drawbar_pull_n: {mean: 0.432547511, std: 0.3215504289, n: 410}
ground_fx_n: {mean: 0.432547511, std: 0.3215504289, n: 410}
normal_load_n: {mean: 2.947380421, std: 0.4645004487, n: 410}
driving_torque_nm: {mean: 0.01365081449, std: 0.004959292946, n: 410}
ground_torque_nm: {mean: 0.01365081449, std: 0.004959292946, n: 410}
contacts: {mean: 6.905406932, std: 1.772817852, n: 410}
entry_angle_rad: {mean: 0.3469765616, std: 0.09249579142, n: 410}
exit_angle_rad: {mean: 0.1607597471, std: 0.1183405397, n: 410}
patch_length_m: {mean: 0.007461707561, std: 0.002283157318, n: 410}
wall_seconds: 640.4747669
simulated_seconds: 3.63001379
shares: {ground_dem: 0.995717281, bullet: 0.003642635074, exchange: 0.0002964829402}
