# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed1/bed/bed.yaml
grains: 6295
recycling:
  shifts: 17
  removed: 9123
  inserted: 8981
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
sinkage_m: {mean: 9.115887793e-05, std: 0.0004743297279, n: 410}
slip: {mean: 0.3, std: 2.723834353e-15, n: 410}
drawbar_pull_n: {mean: 0.424600182, std: 0.3270225788, n: 410}
ground_fx_n: {mean: 0.424600182, std: 0.3270225788, n: 410}
normal_load_n: {mean: 2.941747809, std: 0.4828176813, n: 410}
driving_torque_nm: {mean: 0.01360128145, std: 0.004745671016, n: 410}
ground_torque_nm: {mean: 0.01360128145, std: 0.004745671016, n: 410}
contacts: {mean: 7.082536585, std: 2.026670437, n: 410}
entry_angle_rad: {mean: 0.3598243102, std: 0.1248982032, n: 410}
exit_angle_rad: {mean: 0.1671237053, std: 0.1310210536, n: 410}
patch_length_m: {mean: 0.007713759557, std: 0.002618947537, n: 410}
wall_seconds: 258.8714265
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9689892944, bullet: 0.008813314766, exchange: 0.0005829493892}
