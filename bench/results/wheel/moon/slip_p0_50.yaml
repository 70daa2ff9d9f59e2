# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/moon/bed/bed.yaml
grains: 2881
gravity_m_s2: 1.62
set_slip: 0.5
normal_load_set_n: 0.648
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.001571487828
sinkage_m: {mean: -0.001026919151, std: 3.850675793e-05, n: 21}
slip: {mean: 0.5, std: 7.021666937e-17, n: 21}
drawbar_pull_n: {mean: 0.01110160704, std: 0.03783048181, n: 21}
ground_fx_n: {mean: 0.01110160704, std: 0.03783048181, n: 21}
normal_load_n: {mean: 0.4990802629, std: 0.0229127469, n: 21}
driving_torque_nm: {mean: 0.0003681965862, std: 0.0002891908532, n: 21}
ground_torque_nm: {mean: 0.0003681965862, std: 0.0002891908532, n: 21}
contacts: {mean: 9.695238095, std: 1.128927008, n: 21}
entry_angle_rad: {mean: 0.5227264226, std: 0.06020690651, n: 21}
exit_angle_rad: {mean: 0.3830163093, std: 0.02001519015, n: 21}
patch_length_m: {mean: 0.01744131486, std: 0.001164734063, n: 21}
wall_seconds: 567.0469957
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.988232729, bullet: 0.00954044734, exchange: 0.001205403926}
