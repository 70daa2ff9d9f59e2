# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_held/window_seed2/bed/bed.yaml
grains: 6268
recycling:
  shifts: 17
  removed: 9062
  inserted: 8851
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
sinkage_m: {mean: -9.201242322e-05, std: 0.0004228890293, n: 410}
slip: {mean: 0.3, std: 2.72043832e-15, n: 410}
drawbar_pull_n: {mean: 0.5259122769, std: 0.289197205, n: 410}
ground_fx_n: {mean: 0.5259122769, std: 0.289197205, n: 410}
normal_load_n: {mean: 2.937869945, std: 0.428304627, n: 410}
driving_torque_nm: {mean: 0.01443037952, std: 0.004995730245, n: 410}
ground_torque_nm: {mean: 0.01443037952, std: 0.004995730245, n: 410}
contacts: {mean: 6.408441592, std: 2.03515733, n: 410}
entry_angle_rad: {mean: 0.3477467865, std: 0.1150676149, n: 410}
exit_angle_rad: {mean: 0.156892861, std: 0.1340983796, n: 410}
patch_length_m: {mean: 0.007403713222, std: 0.002522812467, n: 410}
wall_seconds: 350.9943145
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9693675051, bullet: 0.008871082252, exchange: 0.0006188405311}
