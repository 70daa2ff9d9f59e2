# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: bench/results/wheel/earth/bed/bed.yaml
grains: 2956
gravity_m_s2: 9.81
set_slip: 0.1
normal_load_set_n: 3.924
wheel_radius_m: 0.02
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 2
coupling_period_s: 0.0002
window_s: [0.1, 0.14]
travel_m: 0.002828678091
sinkage_m: {mean: -0.0008300345962, std: 0.0001201267744, n: 21}
slip: {mean: 0.1, std: 6.604719013e-17, n: 21}
drawbar_pull_n: {mean: 0.8110667681, std: 0.04866110858, n: 21}
ground_fx_n: {mean: 0.8110667681, std: 0.04866110858, n: 21}
normal_load_n: {mean: 3.889873141, std: 0.0712286334, n: 21}
driving_torque_nm: {mean: 0.02179410315, std: 0.0006203181623, n: 21}
ground_torque_nm: {mean: 0.02179410315, std: 0.0006203181623, n: 21}
contacts: {mean: 6, std: 0, n: 21}
entry_angle_rad: {mean: 0.1352777593, std: 0.02254873068, n: 21}
exit_angle_rad: {mean: 0.1176028092, std: 0.02364132543, n: 21}
patch_length_m: {mean: 0.00504267043, std: 2.292004001e-05, n: 21}
wall_seconds: 515.3195186
simulated_seconds: 0.1401209121
shares: {ground_dem: 0.9900286814, bullet: 0.008283771465, exchange: 0.001346487559}
