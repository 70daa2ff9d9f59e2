# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed3/bed/bed.yaml
grains: 6179
recycling:
  shifts: 17
  removed: 8979
  inserted: 8968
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
sinkage_m: {mean: -0.000730992842, std: 0.0008147561158, n: 410}
slip: {mean: 0.3, std: 2.95214431e-15, n: 410}
drawbar_pull_n: {mean: 0.4596139484, std: 0.2914544562, n: 410}
ground_fx_n: {mean: 0.4596139484, std: 0.2914544562, n: 410}
normal_load_n: {mean: 2.947320588, std: 0.4330725113, n: 410}
driving_torque_nm: {mean: 0.01381909392, std: 0.005125155009, n: 410}
ground_torque_nm: {mean: 0.01381909392, std: 0.005125155009, n: 410}
contacts: {mean: 6.159609756, std: 1.854778496, n: 410}
entry_angle_rad: {mean: 0.3477002065, std: 0.1263935638, n: 410}
exit_angle_rad: {mean: 0.1578587254, std: 0.1152701341, n: 410}
patch_length_m: {mean: 0.007414238932, std: 0.002390628623, n: 410}
wall_seconds: 304.7915211
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9692736906, bullet: 0.008919938491, exchange: 0.0005480155399}
