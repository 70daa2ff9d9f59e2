# Material with the mechanism the mismatch analysis found switched on and refitted (regolith_explain). Load it with regolith::calibration::read_material_yaml.
material: {name: qhe, density: 2645, youngs_modulus: 5.0e+07, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: none, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 1, rolling_friction: 0, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0.6, rolling_friction: 0, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
bond: {normal_stiffness: 100000000, shear_stiffness: 85000000, radius_multiplier: 1, normal_strength: 100000, shear_strength: 100000, friction_angle_deg: 0, moment_factor: 1, creation_gap: 0}
mismatch:
  baseline: test/data/mismatch/qhe_friction_only.yaml
  recording_set: data/recordings/qhe-triaxial/manifest.yaml
  mechanism: boundary_friction
  strength: 0.59999999999999998
  refitted:
    friction: 1

