material: concealed test material
source: synthetic laboratory (cylinder_lift angle of repose), 3 gravities x 2 grain sizes
recordings:
  - id: aor-1
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 27.6086089389531, angle_of_repose_deg_std: 1}
  - id: aor-2
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 24.88432638606276, angle_of_repose_deg_std: 1}
  - id: aor-3
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 28.971180049377157, angle_of_repose_deg_std: 1}
  - id: aor-4
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 26.390854146247246, angle_of_repose_deg_std: 1}
  - id: aor-5
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 30.711628086578237, angle_of_repose_deg_std: 1}
  - id: aor-6
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 26.42119012304845, angle_of_repose_deg_std: 1}

