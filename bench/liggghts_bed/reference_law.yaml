# The reference problem's contact law (shared/bench/liggghts/README.md: Hertz + restitution 0.3,
# Mindlin with history, friction 0.5, EPSD2 rolling friction 0.3, E = 45 MPa, nu = 0.3,
# 2900 kg/m^3) as a material file, so that a soil bed can be stepped with exactly the physics
# the engines are compared on (bench/liggghts_bed/run.sh). Walls: the same law and material.
# Not a calibrated material: particles.d50 is the bed's, so that the bed accepts its grains.
material:
  name: reference_law
  density: 2900
  youngs_modulus: 45000000
  poisson_ratio: 0.3
wall_material:
  name: reference_law_wall
  density: 2900
  youngs_modulus: 45000000
  poisson_ratio: 0.3
particles:
  d50: 0.003
  shape: sphere
contact:
  normal: hertz
  damping: restitution
  tangential: mindlin_history
  rolling: epsd2
  adhesion: none
  bond: none
particle_particle:
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.3
  tangential_stiffness_ratio: 1
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0.0001
  adhesive_force_fraction: 0
particle_wall:
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.3
  tangential_stiffness_ratio: 1
  hysteretic_lambda: 0.001
  surface_energy: 0
  adhesive_distance: 0.0001
  adhesive_force_fraction: 0
