material: concealed test material
source: synthetic laboratory (cylinder_lift angle of repose), 3 gravities x 2 grain sizes
recordings:
  - id: aor-1
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.08, cylinder_diameter_m: 0.024, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 18.55243873510653, angle_of_repose_deg_std: 1}
  - id: aor-2
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.11999999999999998, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 19.50738158621792, angle_of_repose_deg_std: 1}
  - id: aor-3
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.08, cylinder_diameter_m: 0.024, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 19.502902351698438, angle_of_repose_deg_std: 1}
  - id: aor-4
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.11999999999999998, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 17.67253941423726, angle_of_repose_deg_std: 1}
  - id: aor-5
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.08, cylinder_diameter_m: 0.024, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 21.619491842389202, angle_of_repose_deg_std: 1}
  - id: aor-6
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.11999999999999998, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 16.840917505739593, angle_of_repose_deg_std: 1}

