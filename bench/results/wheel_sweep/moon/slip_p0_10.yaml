# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.1
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.02852311955
sinkage_m: {mean: 0.0002903550305, std: 0.0001377824215, n: 40}
slip: {mean: 0.1, std: 7.717519324e-15, n: 40}
drawbar_pull_n: {mean: 0.1533822928, std: 0.106064166, n: 40}
ground_fx_n: {mean: 0.1533822928, std: 0.106064166, n: 40}
normal_load_n: {mean: 1.662374351, std: 0.2303054692, n: 40}
driving_torque_nm: {mean: 0.01558667664, std: 0.006832650716, n: 40}
ground_torque_nm: {mean: 0.01558667664, std: 0.006832650716, n: 40}
contacts: {mean: 20.589, std: 2.664978761, n: 40}
entry_angle_rad: {mean: 0.347067901, std: 0.06496942373, n: 40}
exit_angle_rad: {mean: 0.1336600208, std: 0.05214357553, n: 40}
patch_length_m: {mean: 0.01890027477, std: 0.003011044826, n: 40}
wall_seconds: 1315.993308
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9962005048, bullet: 0.001610434536, exchange: 0.0001596244545}
