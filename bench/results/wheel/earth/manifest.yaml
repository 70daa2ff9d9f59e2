material: DEM bed of calibrated FJS-1 (bench/results/wheel/bed_small.yaml), earth
source: simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)
recordings:
- id: slip_p0_00
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0007520331931, sinkage_m_std: 0.000139048248, drawbar_pull_n: 0.4685918903,
    drawbar_pull_n_std: 0.03454148698, driving_torque_nm: 0.01492507676, driving_torque_nm_std: 0.0004997927606}
  series: recording_slip_p0_00.csv
- id: slip_p0_10
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0.1, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0008300345962, sinkage_m_std: 0.0001201267744, drawbar_pull_n: 0.8110667681,
    drawbar_pull_n_std: 0.04866110858, driving_torque_nm: 0.02179410315, driving_torque_nm_std: 0.0006203181623}
  series: recording_slip_p0_10.csv
- id: slip_p0_20
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0.2, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.0008968846116, sinkage_m_std: 0.0001096112458, drawbar_pull_n: 1.013702977,
    drawbar_pull_n_std: 0.04880343371, driving_torque_nm: 0.02537254192, driving_torque_nm_std: 0.0009011175181}
  series: recording_slip_p0_20.csv
- id: slip_p0_30
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0.3, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.000961195524, sinkage_m_std: 8.73307471e-05, drawbar_pull_n: 1.154734006,
    drawbar_pull_n_std: 0.03377355251, driving_torque_nm: 0.02769129941, driving_torque_nm_std: 0.001120861412}
  series: recording_slip_p0_30.csv
- id: slip_p0_50
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0.5, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.001082971612, sinkage_m_std: 3.285613023e-05, drawbar_pull_n: 1.309437984,
    drawbar_pull_n_std: 0.03254011782, driving_torque_nm: 0.02946579235, driving_torque_nm_std: 0.001278966484}
  series: recording_slip_p0_50.csv
- id: slip_p0_70
  test: single_wheel
  conditions: {gravity_m_s2: 9.81, normal_load_n: 3.924, slip: 0.7, wheel_radius_m: 0.02,
    wheel_width_m: 0.02, angular_velocity_rad_s: 2}
  measured: {sinkage_m: -0.001009062476, sinkage_m_std: 3.90019421e-05, drawbar_pull_n: 1.092755183,
    drawbar_pull_n_std: 0.06684403508, driving_torque_nm: 0.02581487383, driving_torque_nm_std: 0.001488562825}
  series: recording_slip_p0_70.csv
