# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed10/bed/bed.yaml
grains: 6272
recycling:
  shifts: 17
  removed: 9150
  inserted: 9078
  max_grains: 6272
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
sinkage_m: {mean: -0.000404636081, std: 0.0005251277388, n: 410}
slip: {mean: 0.3, std: 2.570296438e-15, n: 410}
drawbar_pull_n: {mean: 0.5470414258, std: 0.2730038669, n: 410}
ground_fx_n: {mean: 0.5470414258, std: 0.2730038669, n: 410}
normal_load_n: {mean: 2.945938726, std: 0.4258135008, n: 410}
driving_torque_nm: {mean: 0.01537328861, std: 0.004560871864, n: 410}
ground_torque_nm: {mean: 0.01537328861, std: 0.004560871864, n: 410}
contacts: {mean: 7.5558819, std: 2.024272644, n: 410}
entry_angle_rad: {mean: 0.3793546276, std: 0.09576550773, n: 410}
exit_angle_rad: {mean: 0.1571822749, std: 0.1170557799, n: 410}
patch_length_m: {mean: 0.007852104312, std: 0.002158438281, n: 410}
wall_seconds: 188.1657024
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9706953705, bullet: 0.008728145126, exchange: 0.0004327989797}
