# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed5/bed/bed.yaml
grains: 5301
recycling:
  shifts: 19
  removed: 10161
  inserted: 10091
  max_grains: 5301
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
sinkage_m: {mean: -0.0004651982106, std: 0.000712156598, n: 410}
slip: {mean: 0.3, std: 2.656257369e-15, n: 410}
drawbar_pull_n: {mean: 0.4450695817, std: 0.299634349, n: 410}
ground_fx_n: {mean: 0.4450695817, std: 0.299634349, n: 410}
normal_load_n: {mean: 2.947333622, std: 0.5252446371, n: 410}
driving_torque_nm: {mean: 0.01439747641, std: 0.0047276679, n: 410}
ground_torque_nm: {mean: 0.01439747641, std: 0.0047276679, n: 410}
contacts: {mean: 6.834726573, std: 2.009180046, n: 410}
entry_angle_rad: {mean: 0.3643546913, std: 0.1009878444, n: 410}
exit_angle_rad: {mean: 0.1358157222, std: 0.1215756605, n: 410}
patch_length_m: {mean: 0.007334007838, std: 0.002363405193, n: 410}
wall_seconds: 165.6802186
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9687204674, bullet: 0.009331046144, exchange: 0.0004797172388}
