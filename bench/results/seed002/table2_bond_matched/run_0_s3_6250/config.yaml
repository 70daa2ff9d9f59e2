sample:
  height: 0.14
  diameter: 0.07
  d_min: 0.005
  d_max: 0.0075
  porosity: 0.38
  particles: 0
material: {name: qhe_seed002, density: 1640, youngs_modulus: 1.6e+11, poisson_ratio: 0.3}
particle_particle: {restitution: 0.5, friction: 0.25, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
platen: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
membrane: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
contact: {normal: linear_dashpot, damping: restitution, tangential: linear_coulomb, rolling: none, adhesion: none, bond: parallel_bond}
bond: {normal_stiffness: 16300000000000, shear_stiffness: 13850000000000, radius_multiplier: 1, normal_strength: 100000, shear_strength: 100000, friction_angle_deg: 0, moment_factor: 1, creation_gap: 0}
confinement:
  confining_stress: 6250
  lateral: pressure_membrane
  servo_gain: 0.2
  servo_max_strain_rate: 2
  servo_tolerance: 0.02
  gravity: 0
  membrane_cell: 1
  axial_measurement: mean
preparation:
  prep_friction: 0
  initial_scale: 0.72
  expansion_time: 0.04
  compact_strain_rate: 0.5
  equilibrium_ke_ratio: 1.0e-06
  min_phase_time: 0.01
  max_phase_time: 0.4
shear:
  axial_strain_rate: 0
  inertial_number: 0.001
  max_axial_strain: 0.05
  output_strain_interval: 0.001
  residual_strain_window: 0.01
run:
  seed: 1
  threads: 1
  time_step: 0
  time_step_safety: 0.25
  progress_interval: 0.01
  output_dir: $BENCH_WORK/seed002/table2_bond_matched/run_0_s3_6250
