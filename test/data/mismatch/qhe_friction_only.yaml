# Baseline for the mismatch analysis of data/recordings/qhe-triaxial: seed 002's QH-E grains as
# friction-only Hertz spheres (no rolling resistance, no adhesion, no bonds), friction 0.25 of seed
# 002 Table 1 (the analysis recalibrates it). Layout of calibration::read_material_yaml.
material: {name: qhe, density: 2645, youngs_modulus: 1.0e8, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: none, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.25, rolling_friction: 0, tangential_stiffness_ratio: 1,
                    hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0, rolling_friction: 0, tangential_stiffness_ratio: 1,
                hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
