# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed3/bed/bed.yaml
grains: 6179
recycling:
  shifts: 17
  removed: 9013
  inserted: 9010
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
sinkage_m: {mean: -0.0007376058115, std: 0.000934852163, n: 410}
slip: {mean: 0.3, std: 3.057109627e-15, n: 410}
drawbar_pull_n: {mean: 0.5710319791, std: 0.3198086145, n: 410}
ground_fx_n: {mean: 0.5710319791, std: 0.3198086145, n: 410}
normal_load_n: {mean: 2.954145509, std: 0.507658553, n: 410}
driving_torque_nm: {mean: 0.01612883814, std: 0.005648564025, n: 410}
ground_torque_nm: {mean: 0.01612883814, std: 0.005648564025, n: 410}
contacts: {mean: 6.321658537, std: 1.995629744, n: 410}
entry_angle_rad: {mean: 0.3729795376, std: 0.1322943949, n: 410}
exit_angle_rad: {mean: 0.1436798747, std: 0.1169408805, n: 410}
patch_length_m: {mean: 0.007554857984, std: 0.002674893588, n: 410}
wall_seconds: 170.9376852
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9683312092, bullet: 0.009204371715, exchange: 0.0005231672166}
