# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed12/bed/bed.yaml
grains: 6294
recycling:
  shifts: 17
  removed: 9153
  inserted: 9080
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
sinkage_m: {mean: 0.00021271718, std: 0.0004955476715, n: 410}
slip: {mean: 0.3, std: 2.954310258e-15, n: 410}
drawbar_pull_n: {mean: 0.5134962229, std: 0.3085710237, n: 410}
ground_fx_n: {mean: 0.5134962229, std: 0.3085710237, n: 410}
normal_load_n: {mean: 2.940403818, std: 0.4458965636, n: 410}
driving_torque_nm: {mean: 0.01498114505, std: 0.005034540159, n: 410}
ground_torque_nm: {mean: 0.01498114505, std: 0.005034540159, n: 410}
contacts: {mean: 7.535707317, std: 2.27519141, n: 410}
entry_angle_rad: {mean: 0.3802273321, std: 0.1043675846, n: 410}
exit_angle_rad: {mean: 0.1695038433, std: 0.125989526, n: 410}
patch_length_m: {mean: 0.008048356065, std: 0.002425507782, n: 410}
wall_seconds: 209.011718
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9672761775, bullet: 0.00918372577, exchange: 0.0005811744822}
