material: DEM bed bench/results/wheel_sweep/moon/bed/bed.yaml
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)
recordings:
  - id: slip_p0_00
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: -0.0004334921735, sinkage_m_std: 0.0001336747082, drawbar_pull_n: -0.06490000134, drawbar_pull_n_std: 0.08132040869, driving_torque_nm: 0.004852038208, driving_torque_nm_std: 0.002569801038}
    series: recording_slip_p0_00.csv
  - id: slip_p0_10
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.1, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0002903550305, sinkage_m_std: 0.0001377824215, drawbar_pull_n: 0.1533822928, drawbar_pull_n_std: 0.106064166, driving_torque_nm: 0.01558667664, driving_torque_nm_std: 0.006832650716}
    series: recording_slip_p0_10.csv
  - id: slip_p0_20
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.2, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.0006060690463, sinkage_m_std: 0.0001291057738, drawbar_pull_n: 0.1225227988, drawbar_pull_n_std: 0.09413944365, driving_torque_nm: 0.01364002724, driving_torque_nm_std: 0.004903922637}
    series: recording_slip_p0_20.csv
  - id: slip_p0_30
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.3, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.001643081411, sinkage_m_std: 0.0003780491835, drawbar_pull_n: 0.1734811968, drawbar_pull_n_std: 0.102665278, driving_torque_nm: 0.01757531605, driving_torque_nm_std: 0.004007948973}
    series: recording_slip_p0_30.csv
  - id: slip_p0_50
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.5, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.002288993521, sinkage_m_std: 0.0004814420961, drawbar_pull_n: 0.2978509561, drawbar_pull_n_std: 0.09858689929, driving_torque_nm: 0.02098027122, driving_torque_nm_std: 0.006007018507}
    series: recording_slip_p0_50.csv
  - id: slip_p0_70
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 1.62, slip: 0.7, wheel_radius_m: 0.04, wheel_width_m: 0.03, angular_velocity_rad_s: 2}
    measured: {sinkage_m: 0.002815360931, sinkage_m_std: 0.0007014496219, drawbar_pull_n: 0.3662605969, drawbar_pull_n_std: 0.1147945355, driving_torque_nm: 0.02329028707, driving_torque_nm_std: 0.007107625576}
    series: recording_slip_p0_70.csv
