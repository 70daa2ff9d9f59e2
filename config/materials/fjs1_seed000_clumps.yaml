# FJS-1 as seed 000 models it: clumps of the four CT shape classes (config/clumps/fjs1_mix.yaml,
# equal numbers), Hertz-Mindlin with JKR adhesion, Table 1's parameters at the paper's calibrated
# point (static friction 0.4, rolling friction 0.01), 1 mm equivalent diameter. Provenance: the
# paper's calibration (doc/seed000.md; config/protocols/aor_seed000.yaml is the same model as a
# protocol file); this engine measured 39.1 +- 2.6 deg at that point over three 1,000-clump piles
# and 42.3 deg for one 3,000-clump pile, against the paper's 41.1 and the experiment's 40.9 +- 1.17
# deg. The shape (particles.shape) is relative to this file; a bed of these grains is a bed of
# clumps (BedDescription::shape), scaled to one equivalent diameter within
# particles.scale_tolerance of d50.
# Read by regolith::read_calibrated_material (terrain/) and calibration::read_material_yaml.
material:
  name: fjs1_seed000
  density: 1360             # kg/m^3, Table 1's "bulk density", Rocky's name for the particle material's density
  youngs_modulus: 42.5e6    # Pa, Table 1
  poisson_ratio: 0.25       # Table 1
wall_material:              # not in Table 1: steel
  name: steel
  density: 7850
  youngs_modulus: 200.0e9
  poisson_ratio: 0.3
particles:
  d50: 1.0e-3               # m, equivalent diameter of every class
  shape: ../clumps/fjs1_mix.yaml
contact:                    # Hertz-Mindlin + JKR (config/contact/hertz_jkr.yaml)
  normal: hertz
  damping: restitution
  tangential: mindlin_history
  rolling: epsd2
  adhesion: jkr
  bond: none
particle_particle:
  restitution: 0.5          # Table 1
  friction: 0.4             # the paper's calibrated point
  rolling_friction: 0.01    # the paper's calibrated point
  tangential_stiffness_ratio: 1.0
  surface_energy: 0.01      # J/m^2, Table 1
particle_wall:              # not given: the particles' friction, no adhesion
  restitution: 0.5
  friction: 0.4
  rolling_friction: 0.01
  tangential_stiffness_ratio: 1.0
  surface_energy: 0.0
calibration:
  source: seed 000 (FJS-1, Ansys Rocky), Table 1 and its calibrated point (0.4, 0.01)
  method: funnel_lifted
  gravity_m_s2: 9.81
