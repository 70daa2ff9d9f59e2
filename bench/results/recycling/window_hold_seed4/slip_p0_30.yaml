# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed4/bed/bed.yaml
grains: 6245
recycling:
  shifts: 17
  removed: 9086
  inserted: 9011
  max_grains: 6245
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
sinkage_m: {mean: -0.0003649136325, std: 0.0004470133168, n: 410}
slip: {mean: 0.3, std: 2.829534082e-15, n: 410}
drawbar_pull_n: {mean: 0.4641579045, std: 0.3114964043, n: 410}
ground_fx_n: {mean: 0.4641579045, std: 0.3114964043, n: 410}
normal_load_n: {mean: 2.942903616, std: 0.5257182264, n: 410}
driving_torque_nm: {mean: 0.01487839728, std: 0.005094944966, n: 410}
ground_torque_nm: {mean: 0.01487839728, std: 0.005094944966, n: 410}
contacts: {mean: 6.960451861, std: 1.883513315, n: 410}
entry_angle_rad: {mean: 0.3872321772, std: 0.1059585718, n: 410}
exit_angle_rad: {mean: 0.1588026122, std: 0.1126542327, n: 410}
patch_length_m: {mean: 0.007990099464, std: 0.002253709292, n: 410}
wall_seconds: 486.3456471
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9695899589, bullet: 0.01005719795, exchange: 0.0006342505148}
