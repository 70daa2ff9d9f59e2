# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed9/bed/bed.yaml
grains: 6211
recycling:
  shifts: 17
  removed: 9087
  inserted: 9028
  max_grains: 6211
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
sinkage_m: {mean: -0.0003444634043, std: 0.0004868399648, n: 410}
slip: {mean: 0.3, std: 2.694757574e-15, n: 410}
drawbar_pull_n: {mean: 0.4048334131, std: 0.2750758444, n: 410}
ground_fx_n: {mean: 0.4048334131, std: 0.2750758444, n: 410}
normal_load_n: {mean: 2.946669643, std: 0.3568707945, n: 410}
driving_torque_nm: {mean: 0.01300947521, std: 0.004569149796, n: 410}
ground_torque_nm: {mean: 0.01300947521, std: 0.004569149796, n: 410}
contacts: {mean: 7.300415918, std: 1.978124243, n: 410}
entry_angle_rad: {mean: 0.3619261231, std: 0.1102457316, n: 410}
exit_angle_rad: {mean: 0.1521593131, std: 0.1164821626, n: 410}
patch_length_m: {mean: 0.007537428728, std: 0.002203649282, n: 410}
wall_seconds: 174.7499407
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9688625942, bullet: 0.009153467146, exchange: 0.0004670798895}
