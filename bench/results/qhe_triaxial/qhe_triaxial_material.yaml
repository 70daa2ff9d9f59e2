# Calibrated material written by regolith's triaxial calibration (factorial design). Load it with regolith::calibration::read_material_yaml.
material:
  name: qhe
  density: 2645
  youngs_modulus: 371880000
  poisson_ratio: 0.29999999999999999
particles:
  d50: 0.0062500000000000003
  size_distribution: {type: uniform, min: 0.0050000000000000001, max: 0.0074999999999999997}
  shape: sphere
contact:
  normal: hertz
  damping: restitution
  tangential: linear_coulomb
  rolling: epsd2
  adhesion: none
  bond: none
particle_particle:
  restitution: 0.5
  friction: 0.70789960412863606
  rolling_friction: 0.92469413991664151
  tangential_stiffness_ratio: 1
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0
  adhesive_force_fraction: 0
particle_wall:
  restitution: 0.5
  friction: 0
  rolling_friction: 0
  tangential_stiffness_ratio: 1
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0
  adhesive_force_fraction: 0
bond: {normal_stiffness: 100000000, shear_stiffness: 85000000, radius_multiplier: 1, normal_strength: 100000, shear_strength: 100000, friction_angle_deg: 0, moment_factor: 1, creation_gap: 0}
calibration:
  date: 2026-12-17T19:00:41Z
  test: triaxial
  recording_set: data/recordings/qhe-triaxial
  design: factorial
  design_points: 9
  simulations: 27
  failed_runs: 0
  sample: {height_m: 0.14000000000000001, diameter_m: 0.070000000000000007, porosity: 0.38, gravity_m_s2: 9.8100000000000005}
  parameters:
    friction: {value: 0.70789960412863606, lower: 0.68613703191156783, upper: 0.96254662910028621, range: [0.5, 1]}
    rolling_friction: {value: 0.92469413991664151, lower: 0.67968578749466158, upper: 0.99720615624845288, range: [0.5, 1]}
  recordings: [triax-6.25k, triax-12.5k, triax-25k]
  confining_stresses_pa: [6250, 12500, 25000]
  measured_peaks_pa: [40100, 101600, 188200]
  predicted_peaks_pa: [43630.987063829896, 91799.860055423225, 191576.69290594207]
  simulated_peaks_pa: [44109.072589185169, 91629.085700277545, 192758.52399666302]
  measured_strains_at_peak: [0.0077999999999999996, 0.015800000000000002, 0.024199999999999999]
  simulated_strains_at_peak: [0.021000359564255711, 0.028001494015886749, 0.027001591564149403]
  measured_residuals_pa: [7500, 43000, 88000]
  simulated_residuals_pa: [33973.162531672169, 69962.54314881505, 153705.77467632302]
  confirmed: true
  max_peak_error: 0.0999768725482586
  within_tolerance: true
  mohr_coulomb: {measured_phi_deg: 52.662998340155326, measured_c_pa: -540.58990271958919, simulated_phi_deg: 53.036485352918049, simulated_c_pa: -1078.8719035257577}
  response_models:
    kind: quadratic
    response: ln(peak q / Pa)
    equations:
      - ln_q_triax-6.25k = 10.606 + 0.24797*x1 + 0.21704*x2 - 0.065622*x1^2 - 0.051081*x2^2 + 0.044542*x1*x2
      - ln_q_triax-12.5k = 11.351 + 0.25431*x1 + 0.21642*x2 - 0.078808*x1^2 - 0.049869*x2^2 + 0.045484*x1*x2
      - ln_q_triax-25k = 12.092 + 0.28183*x1 + 0.21755*x2 - 0.078948*x1^2 - 0.049357*x2^2 + 0.065044*x1*x2
    r_squared: [0.99812440843117267, 0.999338384581413, 0.99974864228774429]
  inertial_numbers: [0.001, 0.0009999999999999998, 0.001]
  triaxial_config: calibrated_triaxial.yaml
  warnings:
    - "response models: every target is within its model's range but they cannot all be met within 1 std; returning the closest point (max |z| = 1.064)"
    - "confirmation triax-6.25k: porosity after consolidation 0.39840480061869588 differs from the target 0.38 by more than 0.01 (a target denser than frictionless random close packing is not reachable; a looser one needs a higher preparation.prep_friction)"
    - "confirmation triax-12.5k: porosity after consolidation 0.3965393571018152 differs from the target 0.38 by more than 0.01 (a target denser than frictionless random close packing is not reachable; a looser one needs a higher preparation.prep_friction)"
    - "confirmation triax-25k: porosity after consolidation 0.39148894670114709 differs from the target 0.38 by more than 0.01 (a target denser than frictionless random close packing is not reachable; a looser one needs a higher preparation.prep_friction)"
