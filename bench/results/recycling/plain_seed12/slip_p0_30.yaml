# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed12/bed/bed.yaml
grains: 15999
gravity_m_s2: 9.81
set_slip: 0.3
normal_load_set_n: 2.943
wheel_radius_m: 0.015
wheel_width_m: 0.02
grouser_count: 0
grouser_height_m: 0
angular_velocity_rad_s: 8
coupling_period_s: 0.0002
window_s: [1.53, 3.63]
travel_m: 0.2937196916
sinkage_m: {mean: -0.0006391182292, std: 0.0005445443906, n: 410}
slip: {mean: 0.3, std: 2.861176421e-15, n: 410}
drawbar_pull_n: {mean: 0.522375584, std: 0.3176385146, n: 410}
ground_fx_n: {mean: 0.522375584, std: 0.3176385146, n: 410}
normal_load_n: {mean: 2.94397089, std: 0.3799324983, n: 410}
driving_torque_nm: {mean: 0.01379919957, std: 0.004858729405, n: 410}
ground_torque_nm: {mean: 0.01379919957, std: 0.004858729405, n: 410}
contacts: {mean: 6.464780488, std: 1.888551165, n: 410}
entry_angle_rad: {mean: 0.320619778, std: 0.09862556657, n: 410}
exit_angle_rad: {mean: 0.1645475252, std: 0.107646915, n: 410}
patch_length_m: {mean: 0.007147640724, std: 0.002137603549, n: 410}
wall_seconds: 611.8942862
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9958559862, bullet: 0.003512565619, exchange: 0.0002766778589}
