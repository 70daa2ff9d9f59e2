# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed1/bed/bed.yaml
grains: 6295
recycling:
  shifts: 17
  removed: 9177
  inserted: 9062
  max_grains: 6295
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
sinkage_m: {mean: -0.0001862008507, std: 0.0005602582108, n: 410}
slip: {mean: 0.3, std: 2.658196757e-15, n: 410}
drawbar_pull_n: {mean: 0.4632640981, std: 0.2866381577, n: 410}
ground_fx_n: {mean: 0.4632640981, std: 0.2866381577, n: 410}
normal_load_n: {mean: 2.941383293, std: 0.4778996737, n: 410}
driving_torque_nm: {mean: 0.0139298856, std: 0.004626136296, n: 410}
ground_torque_nm: {mean: 0.0139298856, std: 0.004626136296, n: 410}
contacts: {mean: 7.024292683, std: 2.034089696, n: 410}
entry_angle_rad: {mean: 0.359956284, std: 0.1002421787, n: 410}
exit_angle_rad: {mean: 0.1554135415, std: 0.1234644416, n: 410}
patch_length_m: {mean: 0.007562644866, std: 0.002439050428, n: 410}
wall_seconds: 439.7501059
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9720573446, bullet: 0.009763457158, exchange: 0.0006119080937}
