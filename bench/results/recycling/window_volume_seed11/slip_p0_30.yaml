# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/window_seed11/bed/bed.yaml
grains: 6220
recycling:
  shifts: 17
  removed: 9073
  inserted: 9032
  max_grains: 6220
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
sinkage_m: {mean: -0.0005248209712, std: 0.000373743725, n: 410}
slip: {mean: 0.3, std: 3.106192602e-15, n: 410}
drawbar_pull_n: {mean: 0.4772293846, std: 0.3099581424, n: 410}
ground_fx_n: {mean: 0.4772293846, std: 0.3099581424, n: 410}
normal_load_n: {mean: 2.935209232, std: 0.4158413585, n: 410}
driving_torque_nm: {mean: 0.01370156328, std: 0.005863850326, n: 410}
ground_torque_nm: {mean: 0.01370156328, std: 0.005863850326, n: 410}
contacts: {mean: 5.561103979, std: 1.77378041, n: 410}
entry_angle_rad: {mean: 0.3311932511, std: 0.1207222448, n: 410}
exit_angle_rad: {mean: 0.1403970065, std: 0.1149413989, n: 410}
patch_length_m: {mean: 0.00692832976, std: 0.002621804449, n: 410}
wall_seconds: 218.990124
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9676292879, bullet: 0.00932688939, exchange: 0.0005423806144}
