# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling/plain_seed3/bed/bed.yaml
grains: 15911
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
sinkage_m: {mean: -0.0005149370146, std: 0.0004633140073, n: 410}
slip: {mean: 0.3, std: 2.87666542e-15, n: 410}
drawbar_pull_n: {mean: 0.4342511475, std: 0.2738211854, n: 410}
ground_fx_n: {mean: 0.4342511475, std: 0.2738211854, n: 410}
normal_load_n: {mean: 2.940187644, std: 0.4145729736, n: 410}
driving_torque_nm: {mean: 0.01336668108, std: 0.00504330818, n: 410}
ground_torque_nm: {mean: 0.01336668108, std: 0.00504330818, n: 410}
contacts: {mean: 6.429417202, std: 1.938420674, n: 410}
entry_angle_rad: {mean: 0.328711964, std: 0.1016698721, n: 410}
exit_angle_rad: {mean: 0.1488597861, std: 0.1247039831, n: 410}
patch_length_m: {mean: 0.007024627977, std: 0.002396029651, n: 410}
wall_seconds: 364.0061018
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9965126067, bullet: 0.003072398588, exchange: 0.0001046627895}
