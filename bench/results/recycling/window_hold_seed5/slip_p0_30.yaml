# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed5/bed/bed.yaml
grains: 6259
recycling:
  shifts: 17
  removed: 9103
  inserted: 8943
  max_grains: 6259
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
sinkage_m: {mean: -0.0004736166643, std: 0.0005840716644, n: 410}
slip: {mean: 0.3, std: 3.015304616e-15, n: 410}
drawbar_pull_n: {mean: 0.4367162473, std: 0.2941225749, n: 410}
ground_fx_n: {mean: 0.4367162473, std: 0.2941225749, n: 410}
normal_load_n: {mean: 2.94739726, std: 0.4890651138, n: 410}
driving_torque_nm: {mean: 0.01406481622, std: 0.005490619705, n: 410}
ground_torque_nm: {mean: 0.01406481622, std: 0.005490619705, n: 410}
contacts: {mean: 6.435363286, std: 2.111580418, n: 410}
entry_angle_rad: {mean: 0.359541944, std: 0.110584501, n: 410}
exit_angle_rad: {mean: 0.1387908133, std: 0.1150906406, n: 410}
patch_length_m: {mean: 0.007306884298, std: 0.002398710024, n: 410}
wall_seconds: 304.2189009
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9722581861, bullet: 0.009518303461, exchange: 0.0005503206195}
