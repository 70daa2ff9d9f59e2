simulated_time_s: 2.937820587
drive_start_s: 0.301577951
drive_time_s: 2.636242636
path_length_m: 0.3017789938673179
displacement_m: 0.30130345336443765
start_xyz_m:
- 0.17996454695414435
- -2.832679990121613e-05
- 0.11273150869401835
end_xyz_m:
- 0.4812459252357017
- 0.0036188789937186697
- 0.11323265673892974
lateral_drift_m: 0.0036472057936198857
heading_change_deg: -0.01056355466362618
mean_speed_m_s: 0.11429276245285551
max_abs_pitch_deg: 1.3267619168049778
max_abs_roll_deg: 0.5063335137953004
messages:
  /tf_static: 2
  /clock: 1432
  /wheel_contact_node/wheel_array: 1432
  /joint_states: 1432
  /odom: 1432
  /tf: 1575
  /cmd_vel: 12020
wheels:
  front_left_wheel:
    mean_sinkage_m: -0.001749045371777678
    max_sinkage_m: 0.0024800296858193613
    mean_slip: 0.03821327342302571
    mean_normal_load_n: 1.937194272355628
    mean_drawbar_pull_n: 0.03251082729622885
  front_right_wheel:
    mean_sinkage_m: -0.0021154170037395647
    max_sinkage_m: 0.0018370928302510574
    mean_slip: 0.04988138309392702
    mean_normal_load_n: 1.901427067074348
    mean_drawbar_pull_n: 0.11232332015324208
  rear_left_wheel:
    mean_sinkage_m: -0.0005724645114482246
    max_sinkage_m: 0.003714035653778428
    mean_slip: 0.038284001690035235
    mean_normal_load_n: 2.280725490066011
    mean_drawbar_pull_n: 0.0019372666472712206
  rear_right_wheel:
    mean_sinkage_m: -0.0008893872110630193
    max_sinkage_m: 0.0033867318619395653
    mean_slip: 0.049952111399588994
    mean_normal_load_n: 2.347347103023635
    mean_drawbar_pull_n: 0.006011884420464482
rest_normal_load_sum_n: 8.565302979228868
