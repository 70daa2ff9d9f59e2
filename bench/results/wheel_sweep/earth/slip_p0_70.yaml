# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0.7
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.009507706516
sinkage_m: {mean: 0.0008698232561, std: 0.0005149360614, n: 40}
slip: {mean: 0.7, std: 1.114734459e-14, n: 40}
drawbar_pull_n: {mean: 2.595008822, std: 0.7444052686, n: 40}
ground_fx_n: {mean: 2.595008822, std: 0.7444052686, n: 40}
normal_load_n: {mean: 9.705223328, std: 0.6815810393, n: 40}
driving_torque_nm: {mean: 0.1470564293, std: 0.02885768986, n: 40}
ground_torque_nm: {mean: 0.1470564293, std: 0.02885768986, n: 40}
contacts: {mean: 18.9075, std: 4.044081938, n: 40}
entry_angle_rad: {mean: 0.3576820894, std: 0.04537454036, n: 40}
exit_angle_rad: {mean: 0.3636414393, std: 0.06276906506, n: 40}
patch_length_m: {mean: 0.02818918255, std: 0.002711986366, n: 40}
wall_seconds: 678.0916246
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9967671371, bullet: 0.001352392181, exchange: 0.0001332471361}
