material: DEM bed of calibrated FJS-1 (bench/results/wheel/bed_small.yaml), moon
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)
recordings:
- id: slip_p0_00
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0008794184004, sinkage_m_std: 0.0001985986138, drawbar_pull_n: -0.1668205237,
    drawbar_pull_n_std: 0.05426800992, driving_torque_nm: -0.0001083657614, driving_torque_nm_std: 0.0008070499747}
  series: recording_slip_p0_00.csv
- id: slip_p0_10
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0.1, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0009339661812, sinkage_m_std: 0.0001950584853, drawbar_pull_n: -0.1284341304,
    drawbar_pull_n_std: 0.06200704643, driving_torque_nm: 0.0001406416396, driving_torque_nm_std: 0.0007055593592}
  series: recording_slip_p0_10.csv
- id: slip_p0_20
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0.2, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0009927117219, sinkage_m_std: 0.000203383364, drawbar_pull_n: -0.06454126146,
    drawbar_pull_n_std: 0.04968718588, driving_torque_nm: 0.0005617106306, driving_torque_nm_std: 0.0005849844674}
  series: recording_slip_p0_20.csv
- id: slip_p0_30
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0.3, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.001039168016, sinkage_m_std: 0.0001619359514, drawbar_pull_n: -0.02204652468,
    drawbar_pull_n_std: 0.04211422938, driving_torque_nm: 0.00077046598, driving_torque_nm_std: 0.0004272864808}
  series: recording_slip_p0_30.csv
- id: slip_p0_50
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0.5, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.001026919151, sinkage_m_std: 3.850675793e-05, drawbar_pull_n: 0.01110160704,
    drawbar_pull_n_std: 0.03783048181, driving_torque_nm: 0.0003681965862, driving_torque_nm_std: 0.0002891908532}
  series: recording_slip_p0_50.csv
- id: slip_p0_70
  test: single_wheel
  conditions: {gravity_m_s2: 1.62, normal_load_n: 0.648, slip: 0.7, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0007956177852, sinkage_m_std: 4.460853102e-05, drawbar_pull_n: 0.1303935106,
    drawbar_pull_n_std: 0.04673052214, driving_torque_nm: 0.001945206466, driving_torque_nm_std: 0.001586341631}
  series: recording_slip_p0_70.csv
