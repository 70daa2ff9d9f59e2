# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.5
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.01584617753
sinkage_m: {mean: 0.002288993521, std: 0.0004814420961, n: 40}
slip: {mean: 0.5, std: 3.954430931e-15, n: 40}
drawbar_pull_n: {mean: 0.2978509561, std: 0.09858689929, n: 40}
ground_fx_n: {mean: 0.2978509561, std: 0.09858689929, n: 40}
normal_load_n: {mean: 1.38896165, std: 0.3240419719, n: 40}
driving_torque_nm: {mean: 0.02098027122, std: 0.006007018507, n: 40}
ground_torque_nm: {mean: 0.02098027122, std: 0.006007018507, n: 40}
contacts: {mean: 22.58316667, std: 4.190390033, n: 40}
entry_angle_rad: {mean: 0.3967041172, std: 0.03823167188, n: 40}
exit_angle_rad: {mean: 0.2682246334, std: 0.06116037783, n: 40}
patch_length_m: {mean: 0.02602538504, std: 0.003118114214, n: 40}
wall_seconds: 711.3722942
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9967318914, bullet: 0.001371538499, exchange: 0.0001314811847}
