# Material with the mechanism the mismatch analysis found switched on and refitted (regolith_explain). Load it with regolith::calibration::read_material_yaml.
material: {name: tiny, density: 2645, youngs_modulus: 2.0e+07, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: epsd2, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.3845528987350827, rolling_friction: 0.12183234766052203, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
bond: {normal_stiffness: 100000000, shear_stiffness: 85000000, radius_multiplier: 1, normal_strength: 100000, shear_strength: 100000, friction_angle_deg: 0, moment_factor: 1, creation_gap: 0}
mismatch:
  baseline: ../../../../../test/data/mismatch/tiny_friction_only.yaml
  recording_set: ../set/manifest.yaml
  mechanism: rolling_resistance
  strength: 0.12183234766052203
  refitted:
    friction: 0.38455289873508269

