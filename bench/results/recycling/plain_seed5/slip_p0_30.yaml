# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_plain456/plain_seed5/bed/bed.yaml
grains: 16015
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
sinkage_m: {mean: -0.000693798965, std: 0.0005730901557, n: 410}
slip: {mean: 0.3, std: 2.87270265e-15, n: 410}
drawbar_pull_n: {mean: 0.5755372201, std: 0.2905597499, n: 410}
ground_fx_n: {mean: 0.5755372201, std: 0.2905597499, n: 410}
normal_load_n: {mean: 2.942993222, std: 0.4575271334, n: 410}
driving_torque_nm: {mean: 0.01446835736, std: 0.004757826267, n: 410}
ground_torque_nm: {mean: 0.01446835736, std: 0.004757826267, n: 410}
contacts: {mean: 6.099727856, std: 1.996025183, n: 410}
entry_angle_rad: {mean: 0.3050488802, std: 0.1185652738, n: 410}
exit_angle_rad: {mean: 0.1695301811, std: 0.1174226755, n: 410}
patch_length_m: {mean: 0.006991925033, std: 0.002625640561, n: 410}
wall_seconds: 1017.763807
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9958605144, bullet: 0.003515911596, exchange: 0.0002862534609}
