# Baseline of the concealed-data proofs: soft friction-only Hertz spheres (the analysis
# recalibrates the friction). Layout of calibration::read_material_yaml.
material: {name: tiny, density: 2645, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: none, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.3, rolling_friction: 0, tangential_stiffness_ratio: 1,
                    hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 1,
                hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
