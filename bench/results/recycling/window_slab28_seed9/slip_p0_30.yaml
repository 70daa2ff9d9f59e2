# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed9/bed/bed.yaml
grains: 6211
recycling:
  shifts: 8
  removed: 8521
  inserted: 8468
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
sinkage_m: {mean: -0.0004973803574, std: 0.0006788468257, n: 410}
slip: {mean: 0.3, std: 2.867998944e-15, n: 410}
drawbar_pull_n: {mean: 0.5621244037, std: 0.3306773809, n: 410}
ground_fx_n: {mean: 0.5621244037, std: 0.3306773809, n: 410}
normal_load_n: {mean: 2.946840273, std: 0.413645404, n: 410}
driving_torque_nm: {mean: 0.01508383969, std: 0.005275317415, n: 410}
ground_torque_nm: {mean: 0.01508383969, std: 0.005275317415, n: 410}
contacts: {mean: 6.843414634, std: 2.064865015, n: 410}
entry_angle_rad: {mean: 0.3496446247, std: 0.1244333247, n: 410}
exit_angle_rad: {mean: 0.1494738815, std: 0.1382279174, n: 410}
patch_length_m: {mean: 0.007314958833, std: 0.002620653284, n: 410}
wall_seconds: 254.4209878
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9746414968, bullet: 0.009295677476, exchange: 0.0005756984683}
