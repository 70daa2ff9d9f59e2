# Baseline of the angle-of-repose adhesion proofs (test_discrepancy_aor,
# bench/results/mismatch/aor-adhesion-2000): soft Hertz spheres with a rolling resistance between
# grains (rolling friction 0.3, linear_spring_limit) and no adhesion, on the rough plate of
# aor_friction_only.yaml. The analysis recalibrates the friction.
# Without the grains' rolling resistance a JKR sphere pile hardly steepens until its column
# stands: bonded spheres still roll over each other.
material: {name: tiny_aor, density: 2650, youngs_modulus: 2.0e6, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: linear_spring_limit, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.3, rolling_friction: 0.3, tangential_stiffness_ratio: 1,
                    hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0.5, rolling_friction: 0.5, tangential_stiffness_ratio: 1,
                hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
