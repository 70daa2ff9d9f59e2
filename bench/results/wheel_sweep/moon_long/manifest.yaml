material: DEM bed bench/results/wheel_sweep/moon/bed/bed.yaml
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)
recordings:
  - id: slip_p0_00
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -6.056785186e-05, sinkage_m_std: 0.0005893551465, drawbar_pull_n: -0.04404604231, drawbar_pull_n_std: 0.1321677987, driving_torque_nm: 0.008874619535, driving_torque_nm_std: 0.004538598924}
    series: recording_slip_p0_00.csv
  - id: slip_p0_10
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.1, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0007647748937, sinkage_m_std: 0.0005939621659, drawbar_pull_n: -0.05352422963, drawbar_pull_n_std: 0.13110142, driving_torque_nm: 0.0109293246, driving_torque_nm_std: 0.003993740878}
    series: recording_slip_p0_10.csv
  - id: slip_p0_20
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.2, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.001239121065, sinkage_m_std: 0.0006378972427, drawbar_pull_n: 0.09273644479, drawbar_pull_n_std: 0.1070554065, driving_torque_nm: 0.01781301433, driving_torque_nm_std: 0.004122600842}
    series: recording_slip_p0_20.csv
  - id: slip_p0_30
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.3, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.001881943367, sinkage_m_std: 0.0004875100762, drawbar_pull_n: 0.1980421088, drawbar_pull_n_std: 0.1179702268, driving_torque_nm: 0.02076729714, driving_torque_nm_std: 0.006037011015}
    series: recording_slip_p0_30.csv
  - id: slip_p0_50
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.5, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.002770179916, sinkage_m_std: 0.0005035320389, drawbar_pull_n: 0.1998022142, drawbar_pull_n_std: 0.1228956425, driving_torque_nm: 0.02233612572, driving_torque_nm_std: 0.008432920274}
    series: recording_slip_p0_50.csv
  - id: slip_p0_70
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.7, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.004579884151, sinkage_m_std: 0.0002598224557, drawbar_pull_n: 0.1524933048, drawbar_pull_n_std: 0.1138831203, driving_torque_nm: 0.02222737163, driving_torque_nm_std: 0.005773135624}
    series: recording_slip_p0_70.csv
