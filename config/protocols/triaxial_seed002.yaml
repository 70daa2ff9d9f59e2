# Seed 002's own triaxial model (QH-E, PFC3D; Table 1 and the sample of its section 2), as the
# engine reads it (regolith_triaxial; keys as `regolith_triaxial --print-config` lists them).
# What the paper gives and how it is read here:
#   - 140 x 70 mm flexible cylinder between two rigid plates, 40,980 spheres of 1-1.5 mm, porosity
#     0.38, density 1640 kg/m^3, friction 0.25.
#   - "Normal stiffness 1.0e8 N/m, tangential stiffness 0.85e8 N/m": N/m is a contact spring's unit,
#     so they are read as the linear contact's k_n and k_s. The engine's linear law is
#     K = E L per grain, two grains in series (K = E d / 2 for two grains of diameter d), so
#     E = 2 k_n / d at the mean diameter 1.25 mm: 1.6e11 Pa; k_s / k_n = 0.85. PFC's k_n is one
#     number for every contact; here it varies with the pair's diameters (+-20 % over 1-1.5 mm).
#   - Bond strengths "1.0e5 N/m" are read as stresses, 1.0e5 Pa (a strength per unit length has
#     no meaning in eq. 6). The bond stiffness is not in Table 1 apart from the same two numbers:
#     it is read as 1.0e8 and 0.85e8 Pa/m (stress per unit opening, PFC's unit for a parallel
#     bond's k-bar), bond radius = the smaller grain's radius (lambda = 1).
#   - Not given, chosen here: restitution 0.5 (PFC's local damping has no counterpart in the
#     engine), frictionless plates and membrane, no gravity, strain rate from an inertial number
#     of 1e-3 (quasi-static), bonds made at every contact of the consolidated sample.
sample:
  height: 0.14
  diameter: 0.07
  d_min: 0.001
  d_max: 0.0015
  porosity: 0.38
  particles: 0
material: {name: qhe_seed002, density: 1640, youngs_modulus: 1.6e+11, poisson_ratio: 0.3}
particle_particle: {restitution: 0.5, friction: 0.25, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
platen: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
membrane: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 0.85, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
contact: {normal: linear_dashpot, damping: restitution, tangential: linear_coulomb, rolling: none, adhesion: none, bond: parallel_bond}
bond: {normal_stiffness: 1.0e+08, shear_stiffness: 8.5e+07, radius_multiplier: 1, normal_strength: 1.0e+05, shear_strength: 1.0e+05, friction_angle_deg: 0, moment_factor: 1, creation_gap: 0}
confinement:
  confining_stress: 12500
  lateral: pressure_membrane
  gravity: 0
  axial_measurement: mean
shear:
  inertial_number: 0.001
  max_axial_strain: 0.05
  output_strain_interval: 0.001
  residual_strain_window: 0.01
run:
  seed: 1
  threads: 1
