# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.03169235505
sinkage_m: {mean: -0.0004334921735, std: 0.0001336747082, n: 40}
slip: {mean: -5.639932965e-15, std: 3.209293566e-15, n: 40}
drawbar_pull_n: {mean: -0.06490000134, std: 0.08132040869, n: 40}
ground_fx_n: {mean: -0.06490000134, std: 0.08132040869, n: 40}
normal_load_n: {mean: 1.564444514, std: 0.1926091572, n: 40}
driving_torque_nm: {mean: 0.004852038208, std: 0.002569801038, n: 40}
ground_torque_nm: {mean: 0.004852038208, std: 0.002569801038, n: 40}
contacts: {mean: 15.554, std: 2.954069596, n: 40}
entry_angle_rad: {mean: 0.3055694155, std: 0.05704707036, n: 40}
exit_angle_rad: {mean: 0.0859476264, std: 0.03642624548, n: 40}
patch_length_m: {mean: 0.01544666842, std: 0.002696914814, n: 40}
wall_seconds: 1307.619772
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9965501734, bullet: 0.001314280515, exchange: 7.976626865e-05}
