# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_slab28/window_seed12/bed/bed.yaml
grains: 6294
recycling:
  shifts: 8
  removed: 8606
  inserted: 8480
  max_grains: 6294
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
sinkage_m: {mean: -0.0003055430398, std: 0.0005015932559, n: 410}
slip: {mean: 0.3, std: 2.926344576e-15, n: 410}
drawbar_pull_n: {mean: 0.5283658086, std: 0.2560388001, n: 410}
ground_fx_n: {mean: 0.5283658086, std: 0.2560388001, n: 410}
normal_load_n: {mean: 2.947299797, std: 0.4677060429, n: 410}
driving_torque_nm: {mean: 0.01476555121, std: 0.005031175349, n: 410}
ground_torque_nm: {mean: 0.01476555121, std: 0.005031175349, n: 410}
contacts: {mean: 6.722408216, std: 2.109509871, n: 410}
entry_angle_rad: {mean: 0.3525708044, std: 0.12156798, n: 410}
exit_angle_rad: {mean: 0.1564375906, std: 0.1254670091, n: 410}
patch_length_m: {mean: 0.00746161057, std: 0.002470213207, n: 410}
wall_seconds: 268.6459533
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9720196084, bullet: 0.008798864327, exchange: 0.0005790935211}
