# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel_sweep/moon/bed/bed.yaml
grains: 36148
gravity_m_s2: 1.62
set_slip: 0.7
normal_load_set_n: 1.62
wheel_radius_m: 0.04
wheel_width_m: 0.03
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.35, 0.55]
travel_m: 0.009507706516
sinkage_m: {mean: 0.002815360931, std: 0.0007014496219, n: 40}
slip: {mean: 0.7, std: 2.772253393e-15, n: 40}
drawbar_pull_n: {mean: 0.3662605969, std: 0.1147945355, n: 40}
ground_fx_n: {mean: 0.3662605969, std: 0.1147945355, n: 40}
normal_load_n: {mean: 1.440506471, std: 0.4319547227, n: 40}
driving_torque_nm: {mean: 0.02329028707, std: 0.007107625576, n: 40}
ground_torque_nm: {mean: 0.02329028707, std: 0.007107625576, n: 40}
contacts: {mean: 21.46666667, std: 2.998748457, n: 40}
entry_angle_rad: {mean: 0.4604781238, std: 0.03242356559, n: 40}
exit_angle_rad: {mean: 0.4342280584, std: 0.08675220759, n: 40}
patch_length_m: {mean: 0.03453332394, std: 0.002908806125, n: 40}
wall_seconds: 704.319964
simulated_seconds: 0.5500207399
shares: {ground_dem: 0.9968268763, bullet: 0.001246617845, exchange: 0.0001667299693}
