# DEM single-wheel recordings: the slip sweep of bench/results/wheel_sweep (README there), a 40 mm
# wheel, 30 mm wide, of 1.0 kg (wheel + mount) on a calibrated FJS-1 bed at 1 g and 1/6 g.
material: DEM bed of calibrated FJS-1 (config/materials/fjs1_calibrated.yaml; bench/results/wheel_sweep/bed.yaml), prepared at each gravity
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation), 2026-12-24
recordings:
  - id: g1_slip_p0_00
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -0.0003425878883, sinkage_m_std: 0.0003821183936, drawbar_pull_n: -0.4925626857, drawbar_pull_n_std: 0.4610132843, driving_torque_nm: 0.01834972283, driving_torque_nm_std: 0.01348733812}
    series: g1_slip_p0_00.csv
  - id: g1_slip_p0_10
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.1, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -0.0001897918302, sinkage_m_std: 0.000467850512, drawbar_pull_n: 0.9480045726, drawbar_pull_n_std: 0.4962239455, driving_torque_nm: 0.07251916742, driving_torque_nm_std: 0.00910688062}
    series: g1_slip_p0_10.csv
  - id: g1_slip_p0_20
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.2, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 4.754256264e-06, sinkage_m_std: 0.0005016226554, drawbar_pull_n: 1.366545722, drawbar_pull_n_std: 0.5299104437, driving_torque_nm: 0.09332300276, driving_torque_nm_std: 0.01407477418}
    series: g1_slip_p0_20.csv
  - id: g1_slip_p0_30
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.3, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0001268716875, sinkage_m_std: 0.0004274432007, drawbar_pull_n: 2.02362703, drawbar_pull_n_std: 0.4799159915, driving_torque_nm: 0.1182588216, driving_torque_nm_std: 0.01602898031}
    series: g1_slip_p0_30.csv
  - id: g1_slip_p0_50
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.5, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0008914623317, sinkage_m_std: 0.0002851513608, drawbar_pull_n: 3.076080504, drawbar_pull_n_std: 0.4837157378, driving_torque_nm: 0.1569288923, driving_torque_nm_std: 0.0196989981}
    series: g1_slip_p0_50.csv
  - id: g1_slip_p0_70
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.7, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0008698232561, sinkage_m_std: 0.0005149360614, drawbar_pull_n: 2.595008822, drawbar_pull_n_std: 0.7444052686, driving_torque_nm: 0.1470564293, driving_torque_nm_std: 0.02885768986}
    series: g1_slip_p0_70.csv
  - id: g16_slip_p0_00
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -6.056785186e-05, sinkage_m_std: 0.0005893551465, drawbar_pull_n: -0.04404604231, drawbar_pull_n_std: 0.1321677987, driving_torque_nm: 0.008874619535, driving_torque_nm_std: 0.004538598924}
    series: g16_slip_p0_00.csv
  - id: g16_slip_p0_10
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.1, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0007647748937, sinkage_m_std: 0.0005939621659, drawbar_pull_n: -0.05352422963, drawbar_pull_n_std: 0.13110142, driving_torque_nm: 0.0109293246, driving_torque_nm_std: 0.003993740878}
    series: g16_slip_p0_10.csv
  - id: g16_slip_p0_20
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.2, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.001239121065, sinkage_m_std: 0.0006378972427, drawbar_pull_n: 0.09273644479, drawbar_pull_n_std: 0.1070554065, driving_torque_nm: 0.01781301433, driving_torque_nm_std: 0.004122600842}
    series: g16_slip_p0_20.csv
  - id: g16_slip_p0_30
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.3, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.001881943367, sinkage_m_std: 0.0004875100762, drawbar_pull_n: 0.1980421088, drawbar_pull_n_std: 0.1179702268, driving_torque_nm: 0.02076729714, driving_torque_nm_std: 0.006037011015}
    series: g16_slip_p0_30.csv
  - id: g16_slip_p0_50
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.5, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.002770179916, sinkage_m_std: 0.0005035320389, drawbar_pull_n: 0.1998022142, drawbar_pull_n_std: 0.1228956425, driving_torque_nm: 0.02233612572, driving_torque_nm_std: 0.008432920274}
    series: g16_slip_p0_50.csv
  - id: g16_slip_p0_70
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.7, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.004579884151, sinkage_m_std: 0.0002598224557, drawbar_pull_n: 0.1524933048, drawbar_pull_n_std: 0.1138831203, driving_torque_nm: 0.02222737163, driving_torque_nm_std: 0.005773135624}
    series: g16_slip_p0_70.csv
