# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed7/bed/bed.yaml
grains: 6247
recycling:
  shifts: 17
  removed: 9073
  inserted: 8925
  max_grains: 6247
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
sinkage_m: {mean: -0.0002419104353, std: 0.0004570360627, n: 410}
slip: {mean: 0.3, std: 2.969346463e-15, n: 410}
drawbar_pull_n: {mean: 0.5269787158, std: 0.2772219633, n: 410}
ground_fx_n: {mean: 0.5269787158, std: 0.2772219633, n: 410}
normal_load_n: {mean: 2.935674296, std: 0.4684161246, n: 410}
driving_torque_nm: {mean: 0.01460894644, std: 0.005271407853, n: 410}
ground_torque_nm: {mean: 0.01460894644, std: 0.005271407853, n: 410}
contacts: {mean: 5.861278562, std: 1.778681619, n: 410}
entry_angle_rad: {mean: 0.3451520665, std: 0.1011715608, n: 410}
exit_angle_rad: {mean: 0.1533482329, std: 0.1182231303, n: 410}
patch_length_m: {mean: 0.007325135434, std: 0.002293894465, n: 410}
wall_seconds: 189.1624866
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9697015092, bullet: 0.009180555094, exchange: 0.0005039263213}
