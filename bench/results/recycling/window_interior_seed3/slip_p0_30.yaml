# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_final/window_seed3/bed/bed.yaml
grains: 5234
recycling:
  shifts: 19
  removed: 9959
  inserted: 9825
  max_grains: 5234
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
sinkage_m: {mean: -8.966094505e-05, std: 0.000531960666, n: 410}
slip: {mean: 0.3, std: 3.130200011e-15, n: 410}
drawbar_pull_n: {mean: 0.3840368965, std: 0.3868260186, n: 410}
ground_fx_n: {mean: 0.3840368965, std: 0.3868260186, n: 410}
normal_load_n: {mean: 2.94101113, std: 0.4639737533, n: 410}
driving_torque_nm: {mean: 0.014139225, std: 0.005670058086, n: 410}
ground_torque_nm: {mean: 0.014139225, std: 0.005670058086, n: 410}
contacts: {mean: 6.628390244, std: 1.890087343, n: 410}
entry_angle_rad: {mean: 0.3951472092, std: 0.1033866721, n: 410}
exit_angle_rad: {mean: 0.1389660488, std: 0.1197810642, n: 410}
patch_length_m: {mean: 0.007807218647, std: 0.002423164512, n: 410}
wall_seconds: 143.5337331
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9642095075, bullet: 0.01047932595, exchange: 0.0004706634499}
