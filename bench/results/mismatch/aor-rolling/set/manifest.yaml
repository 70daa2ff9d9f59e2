material: concealed test material
source: synthetic laboratory (cylinder_lift angle of repose), 3 gravities x 2 grain sizes
recordings:
  - id: aor-1
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 23.228937612922955, angle_of_repose_deg_std: 1}
  - id: aor-2
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 24.41138124558882, angle_of_repose_deg_std: 1}
  - id: aor-3
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 23.145288716092107, angle_of_repose_deg_std: 1}
  - id: aor-4
    test: angle_of_repose
    conditions: {gravity_m_s2: 3.71, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 22.010551744933192, angle_of_repose_deg_std: 1}
  - id: aor-5
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.003, method: cylinder_lift, plate_diameter_m: 0.16, cylinder_diameter_m: 0.036, lift_speed_m_s: 0.1}
    measured: {angle_of_repose_deg: 22.12685425401904, angle_of_repose_deg_std: 1}
  - id: aor-6
    test: angle_of_repose
    conditions: {gravity_m_s2: 1.62, particle_diameter_m: 0.0045, method: cylinder_lift, plate_diameter_m: 0.23999999999999996, cylinder_diameter_m: 0.053999999999999986, lift_speed_m_s: 0.1224744871391589}
    measured: {angle_of_repose_deg: 22.130741779615185, angle_of_repose_deg_std: 1}

