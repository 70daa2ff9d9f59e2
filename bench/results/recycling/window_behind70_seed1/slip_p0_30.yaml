# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_behind70/window_seed1/bed/bed.yaml
grains: 6295
recycling:
  shifts: 17
  removed: 9146
  inserted: 8987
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
sinkage_m: {mean: 9.423047264e-05, std: 0.0005320711959, n: 410}
slip: {mean: 0.3, std: 2.944130011e-15, n: 410}
drawbar_pull_n: {mean: 0.5049465366, std: 0.3785721754, n: 410}
ground_fx_n: {mean: 0.5049465366, std: 0.3785721754, n: 410}
normal_load_n: {mean: 2.941816909, std: 0.4558062774, n: 410}
driving_torque_nm: {mean: 0.0145695569, std: 0.005227618343, n: 410}
ground_torque_nm: {mean: 0.0145695569, std: 0.005227618343, n: 410}
contacts: {mean: 6.625658537, std: 1.885179667, n: 410}
entry_angle_rad: {mean: 0.3435571232, std: 0.118800072, n: 410}
exit_angle_rad: {mean: 0.1446318202, std: 0.123297307, n: 410}
patch_length_m: {mean: 0.007162336542, std: 0.0025351561, n: 410}
wall_seconds: 139.918583
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9695633017, bullet: 0.008213993578, exchange: 0.0003202932523}
