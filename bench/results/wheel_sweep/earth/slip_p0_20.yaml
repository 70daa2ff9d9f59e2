# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0.2
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.02535388404
sinkage_m: {mean: 4.754256264e-06, std: 0.0005016226554, n: 40}
slip: {mean: 0.2, std: 1.405339016e-14, n: 40}
drawbar_pull_n: {mean: 1.366545722, std: 0.5299104437, n: 40}
ground_fx_n: {mean: 1.366545722, std: 0.5299104437, n: 40}
normal_load_n: {mean: 9.78625924, std: 0.452078827, n: 40}
driving_torque_nm: {mean: 0.09332300276, std: 0.01407477418, n: 40}
ground_torque_nm: {mean: 0.09332300276, std: 0.01407477418, n: 40}
contacts: {mean: 22.814, std: 1.977526038, n: 40}
entry_angle_rad: {mean: 0.2941050111, std: 0.0255482418, n: 40}
exit_angle_rad: {mean: 0.2107070849, std: 0.03691590714, n: 40}
patch_length_m: {mean: 0.01995220551, std: 0.001869078745, n: 40}
wall_seconds: 761.3323704
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9965278081, bullet: 0.001387047386, exchange: 0.0001341469468}
