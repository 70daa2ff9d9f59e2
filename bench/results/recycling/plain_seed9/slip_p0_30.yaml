# Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples
ok: true
failure: ""
bed: $BENCH_WORK/recycling_volume/plain_seed9/bed/bed.yaml
grains: 15934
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
sinkage_m: {mean: -0.0005196150189, std: 0.0004893671644, n: 410}
slip: {mean: 0.3, std: 2.984589652e-15, n: 410}
drawbar_pull_n: {mean: 0.5105004219, std: 0.3512071279, n: 410}
ground_fx_n: {mean: 0.5105004219, std: 0.3512071279, n: 410}
normal_load_n: {mean: 2.950655563, std: 0.4261434663, n: 410}
driving_torque_nm: {mean: 0.01435224174, std: 0.005310775925, n: 410}
ground_torque_nm: {mean: 0.01435224174, std: 0.005310775925, n: 410}
contacts: {mean: 6.474634146, std: 1.988022445, n: 410}
entry_angle_rad: {mean: 0.3333606814, std: 0.1150108264, n: 410}
exit_angle_rad: {mean: 0.1507746228, std: 0.1189202121, n: 410}
patch_length_m: {mean: 0.007114532179, std: 0.002571007291, n: 410}
wall_seconds: 678.9840486
simulated_seconds: 3.63001379
shares: {ground_dem: 0.9964135981, bullet: 0.003058108183, exchange: 0.0002251998973}
