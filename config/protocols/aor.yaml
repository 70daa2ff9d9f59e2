# Angle-of-repose test (regolith_aor, run_angle_of_repose). SI units. Every key is optional: a
# missing key takes the default shown here (the built-in AorConfig() defaults are the same values).
#
# Defaults: seed 001's ISO 4324 funnel test (fill the funnel with the cap closed, settle, open the
# cap, let the pile form on the plate, stop when the kinetic energy per particle is below a
# threshold; AR by Welsch line fits on many sections with a 10 d50 crop), its Table 1 material and
# Table 2 interactions, 1.5 mm monodisperse spheres, scaled down from its 19,514 particles to 3000
# so that one test runs in minutes on 2 cores. Particles that roll off the plate are deleted.

method: funnel               # funnel (seed 001, ISO 4324) | funnel_lifted (seed 000: the outlet is kept
                             # lift_gap_diameters d50 above the pile tip) | cylinder_lift (faster). Default funnel

geometry:                    # the funnel outlet is on the axis x = y = 0; the plate is at z = 0
  funnel_outlet_diameter: 0.010   # m, ISO 4324 outlet (must exceed 2 particle diameters; < 5 warns). Default 0.010
  funnel_top_diameter: 0.040      # m, diameter at the top of the cone. Default 0.040
  funnel_cone_height: 0.030       # m, height of the conical part. Default 0.030
  funnel_cylinder_height: 0.020   # m, straight part above the cone; extended automatically (with a
                                  # warning) when the particles would fill more than
                                  # particles.fill_max_volume_fraction of the funnel. Default 0.020
  funnel_height: 0.040            # m, outlet above the plate (funnel). Default 0.040
  lift_gap_diameters: 4           # d50, funnel_lifted: outlet kept this far above the pile tip
                                  # (seed 000: within 5 mm; 4 x 1.5 mm = 6 mm); it also starts there. Default 4
  plate_diameter: 0.10            # m, circular plate; particles past its rim fall and are deleted. Default 0.10
  cylinder_diameter: 0.030        # m, cylinder_lift: inner diameter of the lifted cylinder. Default 0.030
  cylinder_height: 0.060          # m, cylinder_lift: height (extended like the funnel). Default 0.060
  lift_speed: 0.05                # m/s, cylinder_lift: lift speed; funnel_lifted: fastest funnel rise. Default 0.05

particles:
  count: 3000                     # number of particles (clumps for a clump shape). Default 3000
  d50: 1.5e-3                     # m, diameter of the monodisperse spheres (seed 001: 1.5 mm) and the
                                  # d50 the crop uses; with size_distribution its d50 is used. Default 1.5e-3
  # size_distribution:            # optional, a SizeDistribution map (world/size_distribution.hpp),
  #   type: uniform               # e.g. uniform 1.2-1.8 mm on a number basis. Default: absent (monodisperse)
  #   units: mm
  #   min: 1.2
  #   max: 1.8
  shape: sphere                   # sphere | path of a clump template YAML (config/clumps/*.yaml, relative to
                                  # this file, the working folder or the source tree), scaled to the
                                  # equivalent diameter d50, or of a shape-class mix (config/clumps/
                                  # fjs1_mix.yaml: templates by number fraction, each scaled to d50).
                                  # Default sphere
  fill_method: lattice            # lattice (jittered FCC, lowest sites first: settles fastest) | random |
                                  # auto (insertion.hpp). Default lattice
  fill_max_volume_fraction: 0.5   # -, in (0, 0.6]: the container is made taller when the fill would exceed
                                  # this solid fraction. Default 0.5

material:                         # the particles (seed 001 Table 1, JSC-1A)
  name: jsc1a                     # Default jsc1a
  density: 2900                   # kg/m^3, grain (solid) density. Default 2900
  youngs_modulus: 45.0e6          # Pa. Default 45e6
  poisson_ratio: 0.5              # -, in (-1, 0.5]. Default 0.5

wall_material:                    # plate, funnel, cap, cylinder (not in seed 001: steel assumed)
  name: steel                     # Default steel
  density: 7850                   # kg/m^3 (walls are rigid; used for nothing but the record). Default 7850
  youngs_modulus: 200.0e9         # Pa. Default 200e9
  poisson_ratio: 0.3              # -. Default 0.3

contact:                          # sub-model per slot (contact/registry.cpp lists them)
  normal: hertz                   # hertz | linear_dashpot | hysteretic_linear. Default hertz (seed 001 sec. 3.2)
  damping: seed001                # seed001 (eta_H = sqrt(5)/2 eta, eq. 14) | restitution (exact) | none. Default seed001
  tangential: linear_coulomb      # linear_coulomb (eqs. 18-20) | mindlin_deresiewicz | mindlin_history | none.
                                  # Default linear_coulomb
  rolling: linear_spring_limit    # linear_spring_limit (eqs. 21-24) | epsd2 | none. Default linear_spring_limit
  adhesion: none                  # none | weight_fraction | distance_fraction | jkr. Default none.
                                  # weight_fraction pulls with f_adh x the lighter grain's weight (at 9.81
                                  # m/s^2, whatever the gravity) within delta_adh: the reading of seed 001's
                                  # model under which its Table 5 ranges are physical. Seed 001 Table 2 has adhesion
                                  # (distance 0.1 mm, force fraction 0.2), but the engine's distance_fraction
                                  # pulls with f_adh * K_nl * delta_adh = 0.2 * 33750 N/m * 1e-4 m ~ 0.7 N at
                                  # E = 45 MPa, about 13,000 particle weights, which locks the funnel. The
                                  # Table 2 values are kept below for when a weight-scaled model exists.
  bond: none                      # none. Default none

particle_particle:                # seed 001 Table 2, particle-particle
  restitution: 0.2                # -, in (0, 1]. Default 0.2
  friction: 0.7                   # -, static = dynamic friction coefficient. Default 0.7
  rolling_friction: 0.2           # -, rolling resistance f_r (not in Table 2; low end of Table 5's 0.2-0.8).
                                  # Default 0.2
  tangential_stiffness_ratio: 1.0 # -, r_K (eq. 20). Default 1
  hysteretic_lambda: 0.001        # -, lambda of eq. 2 (hysteretic_linear only). Default 0.001
  surface_energy: 0.0             # J/m^2, JKR only. Default 0
  adhesive_distance: 1.0e-4       # m, distance_fraction only. Default 1e-4
  adhesive_force_fraction: 0.2    # -, distance_fraction only. Default 0.2

particle_wall:                    # seed 001 Table 2, particle-boundary
  restitution: 0.3                # Default 0.3
  friction: 0.7                   # Default 0.7
  rolling_friction: 0.2           # Default 0.2
  tangential_stiffness_ratio: 1.0 # Default 1
  hysteretic_lambda: 0.001        # Default 0.001
  surface_energy: 0.0             # Default 0
  adhesive_distance: 1.0e-4       # Default 1e-4
  adhesive_force_fraction: 0.0    # Default 0

gravity: 9.81                     # m/s^2, magnitude along -z (Moon 1.62). Default 9.81

run:
  seed: 1                         # insertion (and clump orientation) seed. Default 1
  threads: 1                      # OpenMP threads of this run (a fixed count gives bit-identical runs). Default 1
  time_step: 0                    # s, 0 = time_step_safety x the critical (Rayleigh) time step. Default 0
  time_step_safety: 0.2           # -, in (0, 0.5]. Default 0.2
  settle_ke_per_particle: 1.0e-9  # J, the settle phase (cap closed) ends below this. Default 1e-9
  stop_ke_per_particle: 1.0e-9    # J, the pile is at rest below this (checked once the funnel is empty, its
                                  # flow has stalled, or the cylinder is off). Default 1e-9
  min_settle_time: 0.05           # s, the settle phase lasts at least this long. Default 0.05
  stall_time: 0.2                 # s without any particle leaving the funnel: the flow is over (the pile has
                                  # reached the outlet, or the grains arched; a warning says so). Default 0.2
  max_time: 10                    # s of simulated time; then stop with a warning and measure anyway. Default 10
  check_interval: 0.002           # s between kinetic-energy checks and deletion of fallen particles. Default 0.002
  progress_interval: 0.01         # s of simulated time between progress callbacks. Default 0.01

measure:                          # protocols/aor_measure.hpp
  num_sections: 36                # vertical planes through the axis (2 sides each). Default 36
  section_half_thickness_d50: 1.5 # d50, slab half-thickness around each plane. Default 1.5
  bin_width_d50: 1.0              # d50, radial bin width of the surface profile. Default 1
  crop_top_d50: 10.0              # d50, cropped below the apex (seed 001: >= 10 particle sizes). Default 10
  crop_bottom_d50: 10.0           # d50, cropped above the plate. Default 10
  min_fit_fraction: 0.3333333333333333  # -, crops are scaled down (with a warning) when they would leave
                                  # less than this fraction of the pile height to fit. Default 1/3
  welsch_c: 2.9846                # -, Welsch constant (x 1.4826 MAD). Default 2.9846
  max_iterations: 50              # IRLS iterations per side. Default 50
  tolerance: 1.0e-10              # -, IRLS convergence. Default 1e-10
  min_points_per_side: 5          # surface bins needed to fit a side. Default 5

output:
  dir: ""                         # folder for config.yaml, result.yaml, profile.csv, section.csv,
                                  # section.png and vtk/ (ParaView .pvd); empty = no files. Default ""
  vtk_interval: 0                 # s between VTK frames; 0 = the final pile only. Default 0
