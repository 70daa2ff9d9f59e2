# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.3
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.02218464854
sinkage_m: {mean: 0.001643081411, std: 0.0003780491835, n: 40}
slip: {mean: 0.3, std: 3.658297286e-15, n: 40}
drawbar_pull_n: {mean: 0.1734811968, std: 0.102665278, n: 40}
ground_fx_n: {mean: 0.1734811968, std: 0.102665278, n: 40}
normal_load_n: {mean: 1.534976212, std: 0.1204764765, n: 40}
driving_torque_nm: {mean: 0.01757531605, std: 0.004007948973, n: 40}
ground_torque_nm: {mean: 0.01757531605, std: 0.004007948973, n: 40}
contacts: {mean: 22.12733333, std: 2.802024421, n: 40}
entry_angle_rad: {mean: 0.3793874202, std: 0.05146661585, n: 40}
exit_angle_rad: {mean: 0.2160094236, std: 0.05048005469, n: 40}
patch_length_m: {mean: 0.0233583567, std: 0.003559964475, n: 40}
wall_seconds: 742.2237255
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9966490855, bullet: 0.001541574905, exchange: 0.0001073716957}
