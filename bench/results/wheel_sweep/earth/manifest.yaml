material: DEM bed bench/results/wheel_sweep/earth/bed/bed.yaml
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)
recordings:
  - id: slip_p0_00
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -0.0003425878883, sinkage_m_std: 0.0003821183936, drawbar_pull_n: -0.4925626857, drawbar_pull_n_std: 0.4610132843, driving_torque_nm: 0.01834972283, driving_torque_nm_std: 0.01348733812}
    series: recording_slip_p0_00.csv
  - id: slip_p0_10
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.1, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -0.0001897918302, sinkage_m_std: 0.000467850512, drawbar_pull_n: 0.9480045726, drawbar_pull_n_std: 0.4962239455, driving_torque_nm: 0.07251916742, driving_torque_nm_std: 0.00910688062}
    series: recording_slip_p0_10.csv
  - id: slip_p0_20
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.2, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 4.754256264e-06, sinkage_m_std: 0.0005016226554, drawbar_pull_n: 1.366545722, drawbar_pull_n_std: 0.5299104437, driving_torque_nm: 0.09332300276, driving_torque_nm_std: 0.01407477418}
    series: recording_slip_p0_20.csv
  - id: slip_p0_30
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.3, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0001268716875, sinkage_m_std: 0.0004274432007, drawbar_pull_n: 2.02362703, drawbar_pull_n_std: 0.4799159915, driving_torque_nm: 0.1182588216, driving_torque_nm_std: 0.01602898031}
    series: recording_slip_p0_30.csv
  - id: slip_p0_50
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.5, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0008914623317, sinkage_m_std: 0.0002851513608, drawbar_pull_n: 3.076080504, drawbar_pull_n_std: 0.4837157378, driving_torque_nm: 0.1569288923, driving_torque_nm_std: 0.0196989981}
    series: recording_slip_p0_50.csv
  - id: slip_p0_70
    test: single_wheel
    conditions: {gravity_m_s2: 9.81, normal_load_n: 9.81, slip: 0.7, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0008698232561, sinkage_m_std: 0.0005149360614, drawbar_pull_n: 2.595008822, drawbar_pull_n_std: 0.7444052686, driving_torque_nm: 0.1470564293, driving_torque_nm_std: 0.02885768986}
    series: recording_slip_p0_70.csv
