# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed8/bed/bed.yaml
grains: 6254
recycling:
  shifts: 8
  removed: 8556
  inserted: 8468
  max_grains: 6254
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
sinkage_m: {mean: -0.0005370511186, std: 0.0004616256854, n: 410}
slip: {mean: 0.3, std: 2.94696664e-15, n: 410}
drawbar_pull_n: {mean: 0.5029528448, std: 0.325175199, n: 410}
ground_fx_n: {mean: 0.5029528448, std: 0.325175199, n: 410}
normal_load_n: {mean: 2.955495445, std: 0.4392918606, n: 410}
driving_torque_nm: {mean: 0.0149499058, std: 0.005226247119, n: 410}
ground_torque_nm: {mean: 0.0149499058, std: 0.005226247119, n: 410}
contacts: {mean: 6.820487805, std: 1.928183902, n: 410}
entry_angle_rad: {mean: 0.3645420271, std: 0.1169685851, n: 410}
exit_angle_rad: {mean: 0.14415084, std: 0.1338046826, n: 410}
patch_length_m: {mean: 0.007446381236, std: 0.002684944985, n: 410}
wall_seconds: 394.5025724
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9729109276, bullet: 0.009468439177, exchange: 0.0005124854821}
