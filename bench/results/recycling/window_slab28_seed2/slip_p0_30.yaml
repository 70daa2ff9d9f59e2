# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed2/bed/bed.yaml
grains: 6268
recycling:
  shifts: 8
  removed: 8614
  inserted: 8576
  max_grains: 6268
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
sinkage_m: {mean: -0.0003287980152, std: 0.0006493030786, n: 410}
slip: {mean: 0.3, std: 2.898335212e-15, n: 410}
drawbar_pull_n: {mean: 0.4015548033, std: 0.3720291101, n: 410}
ground_fx_n: {mean: 0.4015548033, std: 0.3720291101, n: 410}
normal_load_n: {mean: 2.939822221, std: 0.4458060504, n: 410}
driving_torque_nm: {mean: 0.0138951291, std: 0.005145832077, n: 410}
ground_torque_nm: {mean: 0.0138951291, std: 0.005145832077, n: 410}
contacts: {mean: 6.599969191, std: 2.056095671, n: 410}
entry_angle_rad: {mean: 0.3722778566, std: 0.1175814602, n: 410}
exit_angle_rad: {mean: 0.1325915945, std: 0.1227477036, n: 410}
patch_length_m: {mean: 0.007386672988, std: 0.002409496755, n: 410}
wall_seconds: 351.9610717
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9718544003, bullet: 0.007989057967, exchange: 0.0005096552557}
