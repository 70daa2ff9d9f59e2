# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed9/bed/bed.yaml
grains: 6211
recycling:
  shifts: 17
  removed: 9073
  inserted: 9035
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
sinkage_m: {mean: -0.0003296723461, std: 0.000596493391, n: 410}
slip: {mean: 0.3, std: 2.741391828e-15, n: 410}
drawbar_pull_n: {mean: 0.5176374049, std: 0.3070754736, n: 410}
ground_fx_n: {mean: 0.5176374049, std: 0.3070754736, n: 410}
normal_load_n: {mean: 2.948478752, std: 0.4270201311, n: 410}
driving_torque_nm: {mean: 0.01473796886, std: 0.004730040649, n: 410}
ground_torque_nm: {mean: 0.01473796886, std: 0.004730040649, n: 410}
contacts: {mean: 6.683414634, std: 2.053719638, n: 410}
entry_angle_rad: {mean: 0.3490964059, std: 0.1097531527, n: 410}
exit_angle_rad: {mean: 0.1421594658, std: 0.1370498841, n: 410}
patch_length_m: {mean: 0.007207536281, std: 0.00281984325, n: 410}
wall_seconds: 235.9491089
simulated_seconds: 3.63001379
shares: {ground_dem: 0.969127864, bullet: 0.008831808183, exchange: 0.0005422435905}
