# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/window_seed2/bed/bed.yaml
grains: 5321
recycling: {shifts: 19, removed: 10006, inserted: 9670, max_grains: 5321}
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
sinkage_m: {mean: 0.0002682423846, std: 0.0005048746544, n: 410}
slip: {mean: 0.3, std: 2.862237425e-15, n: 410}
drawbar_pull_n: {mean: 0.2225053755, std: 0.2802911617, n: 410}
ground_fx_n: {mean: 0.2225053755, std: 0.2802911617, n: 410}
normal_load_n: {mean: 2.951866415, std: 0.5160626282, n: 410}
driving_torque_nm: {mean: 0.01318495492, std: 0.004880323261, n: 410}
ground_torque_nm: {mean: 0.01318495492, std: 0.004880323261, n: 410}
contacts: {mean: 7.904092426, std: 2.127492557, n: 410}
entry_angle_rad: {mean: 0.4352362167, std: 0.1037312173, n: 410}
exit_angle_rad: {mean: 0.1304048868, std: 0.1225284439, n: 410}
patch_length_m: {mean: 0.008219879388, std: 0.002465224664, n: 410}
wall_seconds: 196.2717532
simulated_seconds: 3.63001379
shares: {ground_dem: 0.973048962, bullet: 0.009215838132, exchange: 0.0002838622018}
