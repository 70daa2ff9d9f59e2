# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed5/bed/bed.yaml
grains: 6259
recycling:
  shifts: 17
  removed: 9056
  inserted: 8893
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
sinkage_m: {mean: -0.0002710707982, std: 0.0006040361679, n: 410}
slip: {mean: 0.3, std: 2.813761554e-15, n: 410}
drawbar_pull_n: {mean: 0.4637145022, std: 0.2973566783, n: 410}
ground_fx_n: {mean: 0.4637145022, std: 0.2973566783, n: 410}
normal_load_n: {mean: 2.943676465, std: 0.5084363002, n: 410}
driving_torque_nm: {mean: 0.01524304264, std: 0.005261937873, n: 410}
ground_torque_nm: {mean: 0.01524304264, std: 0.005261937873, n: 410}
contacts: {mean: 7.484780488, std: 2.122810467, n: 410}
entry_angle_rad: {mean: 0.4142046178, std: 0.1260047068, n: 410}
exit_angle_rad: {mean: 0.1501951146, std: 0.1328501819, n: 410}
patch_length_m: {mean: 0.008216265197, std: 0.002609875215, n: 410}
wall_seconds: 153.1759182
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9686074672, bullet: 0.008634622397, exchange: 0.0003963425891}
