# NOT a calibrated material: config/materials/fjs1_calibrated.yaml with particle-particle
# rolling_friction set from 0.652 to 0.1 (everything else, the calibration block included, as
# there), for the plate-sinkage check of README.md in this folder: how much of the calibrated
# bed's low Bekker n belongs to the strong rolling resistance that stands in for grain shape.
material:
  name: fjs1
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
  restitution: 0.20000000000000001
  friction: 0.71332487142855427
  rolling_friction: 0.1
  tangential_stiffness_ratio: 1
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
  date: 2026-12-17T18:55:12Z
  design: factorial
  runs: 9
  failed_runs: 0
  method: funnel_lifted
  particles: 3000
  gravity_m_s2: 9.8100000000000005
  parameters:
    friction: {value: 0.71332487142855427, lower: 0.50005543641863215, upper: 0.89999432890542186, range: [0.5, 0.90000000000000002]}
    rolling_friction: {value: 0.65201915814506373, lower: 0.5936911941287798, upper: 0.69999345635103927, range: [0.40000000000000002, 0.69999999999999996]}
  target_angle_deg: 40.899999999999999
  target_std_deg: 1.1699999999999999
  target_source: data/recordings/fjs1-aor/manifest.yaml#aor-1g
  response_model:
    kind: quadratic
    equation: AoR = 38.8426 + 1.18275*x1 + 2.38662*x2 - 1.78314*x1^2 + 0.872007*x2^2 - 0.883561*x1*x2
    coding: symmetric
    terms: ["1", "x1", "x2", "x1^2", "x2^2", "x1*x2"]
    coefficients: [38.842579748951657, 1.1827520316279838, 2.3866169522626186, -1.7831375573210733, 0.87200673830219444, -0.88356080266536585]
    r_squared: 0.96850659800143235
    adjusted_r_squared: 0.91601759467048627
    residual_std_deg: 0.76201880758126683
  predicted_angle_deg: 40.899999735044752
  reachable: true
  consistent_samples: 5017
  confirmed: true
  confirmed_angle_deg: 40.245233572274003
  confirmed_angle_std_deg: 2.1324589305757398
  within_target_std: true
  runs_csv: bench/results/fjs1_aor/runs.csv
  aor_config: bench/results/fjs1_aor/calibrated_aor.yaml
  warnings:
    - recording method 'funnel' differs from the requested 'funnel_lifted'; keeping 'funnel_lifted'
