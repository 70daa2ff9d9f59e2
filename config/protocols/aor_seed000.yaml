# Seed 000's own angle-of-repose model (FJS-1 in Ansys Rocky): multi-sphere particles of its four
# shape classes, Hertz-Mindlin contacts with JKR adhesion, Table 1's material, the funnel lifted
# with the pile so that its outlet stays within 5 mm of the tip. doc/seed000.md puts the results
# beside the paper's; bench/seed000/run.sh runs its friction x rolling-friction grid.
#   build/devel/lib/regolith/regolith_aor config/protocols/aor_seed000.yaml --out out/aor_seed000
# What the paper does not give in numbers, and what is used instead (each says so below): the
# shares of the shape classes and their size distribution (Figures 3 and 7 are pictures), the
# funnel's dimensions (Figure 6 is a picture), the wall interactions, the rolling-resistance model.
# Every key is documented in config/protocols/aor.yaml.
method: funnel_lifted
geometry:
  funnel_outlet_diameter: 0.008   # m, 8 d50 (not given: Figure 6 is a picture)
  funnel_top_diameter: 0.030
  funnel_cone_height: 0.022
  funnel_cylinder_height: 0.015
  funnel_height: 0.040
  lift_gap_diameters: 5           # d50: the paper keeps the outlet within 5 mm of the tip; 5 x 1 mm
  plate_diameter: 0.08
  cylinder_diameter: 0.030
  cylinder_height: 0.060
  lift_speed: 0.05
particles:
  count: 1000                     # clumps (about 5,000 spheres); the paper's count is not given
  d50: 1.0e-3                     # m, equivalent diameter of every class: the paper sieves its FJS-1 at
                                  # 1.0 mm (a 1 mm mesh on the funnel keeps out grains of 1 mm and more)
                                  # and gives the simulated sizes only in a picture (Figure 7)
  shape: ../clumps/fjs1_mix.yaml  # the four shape classes in equal numbers (Figure 3's shares are a picture)
  fill_method: lattice
  fill_max_volume_fraction: 0.5
material:                         # Table 1
  name: fjs1_seed000
  density: 1360                   # kg/m^3, Table 1's "bulk density", Rocky's name for the particle material's density
  youngs_modulus: 42.5e6          # Pa
  poisson_ratio: 0.25
wall_material:                    # the funnel and tray: not in Table 1 (steel assumed)
  name: steel
  density: 7850
  youngs_modulus: 200.0e9
  poisson_ratio: 0.3
contact:                          # Hertz-Mindlin + JKR (config/contact/hertz_jkr.yaml)
  normal: hertz
  damping: restitution
  tangential: mindlin_history
  rolling: epsd2                  # rolling resistance (the paper names Rocky's rolling friction, not its model)
  adhesion: jkr
  bond: none
particle_particle:
  restitution: 0.5                # Table 1
  friction: 0.4                   # Table 1's range 0.2-0.5 (the grid); 0.4 is the paper's best point
  rolling_friction: 0.01          # Table 1's range 0.01-0.15 (the grid); 0.01 is the paper's best point
  tangential_stiffness_ratio: 1.0
  surface_energy: 0.01            # J/m^2, Table 1
particle_wall:                    # not given: the particles' friction, no adhesion (the paper vibrates the
  restitution: 0.5                # funnel and slide at 100 Hz so that the sand does not stick to them)
  friction: 0.4
  rolling_friction: 0.01
  tangential_stiffness_ratio: 1.0
  surface_energy: 0.0
gravity: 9.81
run:
  seed: 1
  threads: 1
  time_step_safety: 0.2
  settle_ke_per_particle: 1.0e-11 # J: the clumps of 1 mm weigh about 7e-6 N (1.5 mm spheres: 5e-5 N)
  stop_ke_per_particle: 1.0e-11
  min_settle_time: 0.05
  stall_time: 0.2
  max_time: 8
  check_interval: 0.002
  progress_interval: 0.01
measure:
  num_sections: 36
  section_half_thickness_d50: 1.5
  bin_width_d50: 1.0
  crop_top_d50: 2.0               # d50: a pile of 1,000 clumps of 1 mm stands about 7 d50 high; the paper
  crop_bottom_d50: 2.0            # fits the edge of its whole photographed profile
