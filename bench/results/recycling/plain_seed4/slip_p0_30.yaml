# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_plain456/plain_seed4/bed/bed.yaml
grains: 15965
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
sinkage_m: {mean: -0.0004806836178, std: 0.0005645818234, n: 410}
slip: {mean: 0.3, std: 2.871233569e-15, n: 410}
drawbar_pull_n: {mean: 0.4831779119, std: 0.303499539, n: 410}
ground_fx_n: {mean: 0.4831779119, std: 0.303499539, n: 410}
normal_load_n: {mean: 2.946904001, std: 0.3832026532, n: 410}
driving_torque_nm: {mean: 0.01323479679, std: 0.004907467599, n: 410}
ground_torque_nm: {mean: 0.01323479679, std: 0.004907467599, n: 410}
contacts: {mean: 6.457550706, std: 1.705444422, n: 410}
entry_angle_rad: {mean: 0.3237617306, std: 0.09508511357, n: 410}
exit_angle_rad: {mean: 0.1504457253, std: 0.1099612588, n: 410}
patch_length_m: {mean: 0.006985288606, std: 0.002158132162, n: 410}
wall_seconds: 1016.310566
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9958494849, bullet: 0.003540421433, exchange: 0.0002710844796}
