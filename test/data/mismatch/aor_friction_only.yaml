# Baseline of the angle-of-repose concealed-data proofs: soft friction-only Hertz spheres (no
# rolling resistance between grains, no adhesion; the analysis recalibrates the friction) on a
# rough plate: particle-wall friction 0.5 and a rolling resistance of 0.5 at the plate only (the
# rolling law's coefficient between grains is 0), without which spheres roll off a plate and
# leave no pile. Layout of calibration::read_material_yaml.
material: {name: tiny_aor, density: 2650, youngs_modulus: 2.0e6, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: linear_spring_limit, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.3, rolling_friction: 0, tangential_stiffness_ratio: 1,
                    hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0.5, rolling_friction: 0.5, tangential_stiffness_ratio: 1,
                hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
