# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70_b/window_seed5/bed/bed.yaml
grains: 6259
recycling:
  shifts: 17
  removed: 9051
  inserted: 8856
  max_grains: 6259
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
sinkage_m: {mean: -0.0002283113052, std: 0.00054617369, n: 410}
slip: {mean: 0.3, std: 2.701294784e-15, n: 410}
drawbar_pull_n: {mean: 0.4521146439, std: 0.2945588747, n: 410}
ground_fx_n: {mean: 0.4521146439, std: 0.2945588747, n: 410}
normal_load_n: {mean: 2.941951243, std: 0.4369819079, n: 410}
driving_torque_nm: {mean: 0.0153403165, std: 0.004697055971, n: 410}
ground_torque_nm: {mean: 0.0153403165, std: 0.004697055971, n: 410}
contacts: {mean: 7.611296534, std: 2.048696044, n: 410}
entry_angle_rad: {mean: 0.3958418398, std: 0.1046252981, n: 410}
exit_angle_rad: {mean: 0.1231588765, std: 0.1131936658, n: 410}
patch_length_m: {mean: 0.007582209007, std: 0.002136030833, n: 410}
wall_seconds: 134.0211109
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9702990307, bullet: 0.008195927633, exchange: 0.0002831953992}
