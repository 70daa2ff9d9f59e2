# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70/window_seed3/bed/bed.yaml
grains: 6179
recycling:
  shifts: 17
  removed: 8992
  inserted: 8970
  max_grains: 6179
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
sinkage_m: {mean: -0.0006041953542, std: 0.0007960309503, n: 410}
slip: {mean: 0.3, std: 2.583371764e-15, n: 410}
drawbar_pull_n: {mean: 0.4833674918, std: 0.2867669664, n: 410}
ground_fx_n: {mean: 0.4833674918, std: 0.2867669664, n: 410}
normal_load_n: {mean: 2.949976106, std: 0.4847944975, n: 410}
driving_torque_nm: {mean: 0.014265104, std: 0.004717890814, n: 410}
ground_torque_nm: {mean: 0.014265104, std: 0.004717890814, n: 410}
contacts: {mean: 6.409560976, std: 1.889723153, n: 410}
entry_angle_rad: {mean: 0.3641737379, std: 0.1037785865, n: 410}
exit_angle_rad: {mean: 0.155951385, std: 0.1209276984, n: 410}
patch_length_m: {mean: 0.007626994967, std: 0.002495558759, n: 410}
wall_seconds: 136.159204
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9693702245, bullet: 0.007897971175, exchange: 0.0002667855785}
