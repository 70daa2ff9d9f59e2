# Calibrated material written by regolith's angle-of-repose calibration (morris design). Load it with regolith::calibration::read_material_yaml.
material:
  name: jsc1a
  density: 2900
  youngs_modulus: 45000000
  poisson_ratio: 0.5
wall_material:
  name: steel
  density: 7850
  youngs_modulus: 200000000000
  poisson_ratio: 0.29999999999999999
particles:
  d50: 0.0015
  shape: sphere
contact:
  normal: hertz
  damping: seed001
  tangential: linear_coulomb
  rolling: linear_spring_limit
  adhesion: none
  bond: none
particle_particle:
  restitution: 0.25
  friction: 0.48962513685695586
  rolling_friction: 0.74111175904836868
  tangential_stiffness_ratio: 0.67998772748142433
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0.0001
  adhesive_force_fraction: 0.20000000000000001
particle_wall:
  restitution: 0.29999999999999999
  friction: 0.69999999999999996
  rolling_friction: 0.20000000000000001
  tangential_stiffness_ratio: 1
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0.0001
  adhesive_force_fraction: 0
calibration:
  date: 2026-12-17T19:28:03Z
  design: morris
  runs: 35
  failed_runs: 0
  method: cylinder_lift
  particles: 1500
  gravity_m_s2: 9.8100000000000005
  parameters:
    friction: {value: 0.48962513685695586, lower: 0.48962513685695586, upper: 0.48962513685695586, range: [0.20000000000000001, 0.5]}
    restitution: {value: 0.25, lower: 0.25, upper: 0.25, range: [0.10000000000000001, 0.40000000000000002]}
    rolling_friction: {value: 0.74111175904836868, lower: 0.74111175904836868, upper: 0.74111175904836868, range: [0.20000000000000001, 0.80000000000000004]}
    tangential_stiffness_ratio: {value: 0.67998772748142433, lower: 0.67998772748142433, upper: 0.67998772748142433, range: [0.20000000000000001, 1]}
  target_angle_deg: 35
  target_std_deg: 1
  target_source: request
  response_model:
    kind: stepwise
    equation: AoR = 9.83692 + 13.2571*x1 + 12.9731*x3 + 6.53241*x4 - 6.86602*x1^2 - 7.19246*x3^2 - 5.44382*x4^2
    coding: unit
    terms: ["1", "x1", "x3", "x4", "x1^2", "x3^2", "x4^2"]
    coefficients: [9.8369199234883844, 13.257141024060667, 12.973074151326111, 6.5324135567507007, -6.8660170628790436, -7.1924556572065157, -5.4438171044420622]
    r_squared: 0.92280697723058158
    adjusted_r_squared: 0.9062656152085633
    residual_std_deg: 0.9207693481995205
  predicted_angle_deg: 24.045831792328055
  reachable: false
  consistent_samples: 0
  confirmed: false
  confirmed_angle_deg: .nan
  confirmed_angle_std_deg: .nan
  within_target_std: false
  morris:
    friction: {mu: 4.2336578578000701, mu_star: 4.2336578578000701, sigma: 3.2117409928002494}
    restitution: {mu: -0.05251884869919584, mu_star: 1.7165241708528896, sigma: 1.9583841538543247}
    rolling_friction: {mu: 6.2387814243183257, mu_star: 6.2387814243183257, sigma: 2.7391774755580296}
    tangential_stiffness_ratio: {mu: 2.0558191251436404, mu_star: 3.2513463768357576, sigma: 2.9937312571758961}
  runs_csv: runs.csv
  aor_config: calibrated_aor.yaml
  warnings:
    - target 0 (AoR = 35 +- 1) is outside the model's reachable range [9.837, 24.05] over the box; returning the closest point (max |z| = 10.95)
