# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70/window_seed4/bed/bed.yaml
grains: 6245
recycling:
  shifts: 17
  removed: 9038
  inserted: 8883
  max_grains: 6245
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
sinkage_m: {mean: -0.000227379575, std: 0.0006342387948, n: 410}
slip: {mean: 0.3, std: 2.874516976e-15, n: 410}
drawbar_pull_n: {mean: 0.3715872987, std: 0.330686595, n: 410}
ground_fx_n: {mean: 0.3715872987, std: 0.330686595, n: 410}
normal_load_n: {mean: 2.943173764, std: 0.5030641772, n: 410}
driving_torque_nm: {mean: 0.0136032549, std: 0.004885614487, n: 410}
ground_torque_nm: {mean: 0.0136032549, std: 0.004885614487, n: 410}
contacts: {mean: 7.316980745, std: 2.060677035, n: 410}
entry_angle_rad: {mean: 0.3874228954, std: 0.1150949722, n: 410}
exit_angle_rad: {mean: 0.151660396, std: 0.1167843409, n: 410}
patch_length_m: {mean: 0.007881353835, std: 0.00236387971, n: 410}
wall_seconds: 137.33365
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9695363879, bullet: 0.008745363491, exchange: 0.0003221359149}
