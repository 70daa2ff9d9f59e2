# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/earth/bed/bed.yaml
grains: 37075
gravity_m_s2: 9.81
set_slip: 0.1
normal_load_set_n: 9.81
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.02852311955
sinkage_m: {mean: -0.0001897918302, std: 0.000467850512, n: 40}
slip: {mean: 0.1, std: 1.010729871e-14, n: 40}
drawbar_pull_n: {mean: 0.9480045726, std: 0.4962239455, n: 40}
ground_fx_n: {mean: 0.9480045726, std: 0.4962239455, n: 40}
normal_load_n: {mean: 9.847817598, std: 0.214669344, n: 40}
driving_torque_nm: {mean: 0.07251916742, std: 0.00910688062, n: 40}
ground_torque_nm: {mean: 0.07251916742, std: 0.00910688062, n: 40}
contacts: {mean: 20.47666667, std: 2.80978145, n: 40}
entry_angle_rad: {mean: 0.2635510377, std: 0.03370711201, n: 40}
exit_angle_rad: {mean: 0.1646680811, std: 0.03665054336, n: 40}
patch_length_m: {mean: 0.01696739506, std: 0.002373893032, n: 40}
wall_seconds: 1309.547786
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9963748274, bullet: 0.001394952719, exchange: 7.999216077e-05}
