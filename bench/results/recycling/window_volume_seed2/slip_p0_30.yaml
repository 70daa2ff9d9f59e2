# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed2/bed/bed.yaml
grains: 6268
recycling:
  shifts: 17
  removed: 9060
  inserted: 8876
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
sinkage_m: {mean: -5.091998483e-05, std: 0.0003692501946, n: 410}
slip: {mean: 0.3, std: 2.745478271e-15, n: 410}
drawbar_pull_n: {mean: 0.4199136918, std: 0.3201140083, n: 410}
ground_fx_n: {mean: 0.4199136918, std: 0.3201140083, n: 410}
normal_load_n: {mean: 2.945953601, std: 0.4510293473, n: 410}
driving_torque_nm: {mean: 0.01346599318, std: 0.004951776898, n: 410}
ground_torque_nm: {mean: 0.01346599318, std: 0.004951776898, n: 410}
contacts: {mean: 6.345365854, std: 1.902706472, n: 410}
entry_angle_rad: {mean: 0.3380436749, std: 0.1130582959, n: 410}
exit_angle_rad: {mean: 0.1395463364, std: 0.1284022395, n: 410}
patch_length_m: {mean: 0.007014900804, std: 0.002562871747, n: 410}
wall_seconds: 215.8541261
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9693655411, bullet: 0.008667429865, exchange: 0.0004898054575}
