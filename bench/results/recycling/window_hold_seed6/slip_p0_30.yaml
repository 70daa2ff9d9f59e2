# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed6/bed/bed.yaml
grains: 6267
recycling:
  shifts: 17
  removed: 9125
  inserted: 8960
  max_grains: 6267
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
sinkage_m: {mean: 0.0002306974988, std: 0.0005168043821, n: 410}
slip: {mean: 0.3, std: 2.693557878e-15, n: 410}
drawbar_pull_n: {mean: 0.4457514321, std: 0.3108253028, n: 410}
ground_fx_n: {mean: 0.4457514321, std: 0.3108253028, n: 410}
normal_load_n: {mean: 2.939025601, std: 0.4677831378, n: 410}
driving_torque_nm: {mean: 0.01517371856, std: 0.004917019618, n: 410}
ground_torque_nm: {mean: 0.01517371856, std: 0.004917019618, n: 410}
contacts: {mean: 7.802439024, std: 2.168408406, n: 410}
entry_angle_rad: {mean: 0.4180416586, std: 0.0994940471, n: 410}
exit_angle_rad: {mean: 0.143808136, std: 0.1196151596, n: 410}
patch_length_m: {mean: 0.008194482339, std: 0.002431340971, n: 410}
wall_seconds: 280.0507337
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9722059234, bullet: 0.009288954324, exchange: 0.0005679025471}
