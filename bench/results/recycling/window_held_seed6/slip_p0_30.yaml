# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed6/bed/bed.yaml
grains: 6267
recycling:
  shifts: 17
  removed: 9065
  inserted: 8852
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
sinkage_m: {mean: 0.0002843757948, std: 0.0005594770053, n: 410}
slip: {mean: 0.3, std: 2.738694407e-15, n: 410}
drawbar_pull_n: {mean: 0.3723396675, std: 0.311425514, n: 410}
ground_fx_n: {mean: 0.3723396675, std: 0.311425514, n: 410}
normal_load_n: {mean: 2.932473596, std: 0.4776543461, n: 410}
driving_torque_nm: {mean: 0.01414631863, std: 0.004658624501, n: 410}
ground_torque_nm: {mean: 0.01414631863, std: 0.004658624501, n: 410}
contacts: {mean: 7.489391528, std: 2.049083051, n: 410}
entry_angle_rad: {mean: 0.3918772647, std: 0.1048721157, n: 410}
exit_angle_rad: {mean: 0.1556512878, std: 0.1280237999, n: 410}
patch_length_m: {mean: 0.00799940088, std: 0.002369737074, n: 410}
wall_seconds: 239.1997775
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9710527364, bullet: 0.008957530602, exchange: 0.0005594746718}
