# Material with the mechanism the mismatch analysis found switched on and refitted (regolith_explain). Load it with regolith::calibration::read_material_yaml.
material: {name: tiny_aor, density: 2650, youngs_modulus: 2.0e+06, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: linear_spring_limit, adhesion: jkr, bond: none}
particle_particle: {restitution: 0.5, friction: 0.5282362442843761, rolling_friction: 0.3, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0.0317073079756788, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0.5, rolling_friction: 0.5, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
mismatch:
  baseline: ../../../../../test/data/mismatch/aor_rolling_spheres.yaml
  recording_set: ../set/manifest.yaml
  mechanism: adhesion
  strength: 0.031707307975678799
  refitted:
    friction: 0.5282362442843761

