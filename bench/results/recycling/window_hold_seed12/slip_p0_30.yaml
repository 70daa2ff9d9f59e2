# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed12/bed/bed.yaml
grains: 6294
recycling:
  shifts: 17
  removed: 9169
  inserted: 9097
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
sinkage_m: {mean: -0.0001931842524, std: 0.0005438359514, n: 410}
slip: {mean: 0.3, std: 2.687974637e-15, n: 410}
drawbar_pull_n: {mean: 0.4807023802, std: 0.3054189584, n: 410}
ground_fx_n: {mean: 0.4807023802, std: 0.3054189584, n: 410}
normal_load_n: {mean: 2.943653694, std: 0.3964979651, n: 410}
driving_torque_nm: {mean: 0.01451531324, std: 0.004758943321, n: 410}
ground_torque_nm: {mean: 0.01451531324, std: 0.004758943321, n: 410}
contacts: {mean: 7.156431322, std: 1.948737155, n: 410}
entry_angle_rad: {mean: 0.3720012691, std: 0.1055725073, n: 410}
exit_angle_rad: {mean: 0.1643975821, std: 0.1236399328, n: 410}
patch_length_m: {mean: 0.007859174632, std: 0.002429791435, n: 410}
wall_seconds: 177.3779581
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9683350042, bullet: 0.009282001148, exchange: 0.0004999881492}
