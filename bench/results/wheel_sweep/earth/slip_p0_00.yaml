# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.03169235505
sinkage_m: {mean: -0.0003425878883, std: 0.0003821183936, n: 40}
slip: {mean: -2.127187315e-14, std: 1.620026113e-14, n: 40}
drawbar_pull_n: {mean: -0.4925626857, std: 0.4610132843, n: 40}
ground_fx_n: {mean: -0.4925626857, std: 0.4610132843, n: 40}
normal_load_n: {mean: 9.804980845, std: 0.479809715, n: 40}
driving_torque_nm: {mean: 0.01834972283, std: 0.01348733812, n: 40}
ground_torque_nm: {mean: 0.01834972283, std: 0.01348733812, n: 40}
contacts: {mean: 18.051, std: 4.14057583, n: 40}
entry_angle_rad: {mean: 0.2564191536, std: 0.03563684374, n: 40}
exit_angle_rad: {mean: 0.1166359123, std: 0.03767145819, n: 40}
patch_length_m: {mean: 0.01478998212, std: 0.002547839737, n: 40}
wall_seconds: 1304.820652
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9962395642, bullet: 0.001539010045, exchange: 0.0001637597525}
