# The angle-of-repose protocol of the adhesion proof (bench/results/mismatch/aor-adhesion/README.md):
# 500 soft 3 mm spheres, a cylinder of 8 d50 lifted at 0.1 m/s off a rough plate, the angle fitted
# over 60 % of the pile height (test_discrepancy_aor's pile). The material block is the hidden
# truth (friction 0.5); the analysis replaces it with the baseline material file.
method: cylinder_lift
geometry: {plate_diameter: 0.08, cylinder_diameter: 0.024, cylinder_height: 0.04, lift_speed: 0.1}
particles: {count: 500, d50: 0.003, shape: sphere, fill_method: lattice, fill_max_volume_fraction: 0.5}
material: {name: tiny_aor, density: 2650, youngs_modulus: 2.0e6, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: linear_spring_limit, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.5, rolling_friction: 0, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
particle_wall: {restitution: 0.5, friction: 0.5, rolling_friction: 0.5, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0, adhesive_force_fraction: 0}
gravity: 9.81
run: {seed: 31, threads: 1, max_time: 6}
measure: {num_sections: 18, bin_width_d50: 0.5, min_fit_fraction: 0.6}
