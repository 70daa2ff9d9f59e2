# Drained triaxial compression test (regolith_triaxial, run_triaxial; protocols/triaxial.hpp). SI
# units. Every key is optional: a missing key takes the default shown here (the built-in
# TriaxialConfig() defaults are the same values).
#
# Defaults: seed 002's QH-E test, a 140 x 70 mm cylinder (H/D = 2) of spheres, porosity 0.38,
# friction 0.25, scaled for speed: its 1-1.5 mm spheres x5 (5-7.5 mm, about 2,500 spheres instead of
# 40,980), so that one test runs in 10-60 s on one core (bench/triaxial_bench.sh). Phases: random fill -> frictionless
# radius expansion to the target porosity -> radius servo to the confining stress with the
# preparation friction -> wall servo (plates + cylinder radius) with the test friction -> shearing
# by the top plate at a constant axial strain rate, lateral stress servo-controlled.
# Sign conventions (data/recordings/FORMAT.md): compression positive, volumetric strain positive
# in contraction.
#
# Calibration against data/recordings/qhe-triaxial (measured peak q 40.1 / 101.6 / 188.2 kPa at
# 6.25 / 12.5 / 25 kPa; least-squares Mohr-Coulomb of those three: phi = 52.66 deg, c = -0.54 kPa),
# calibration::calibrate_triaxial through the tool (2026-12-17; full 140 x 70 mm sample, 2513
# spheres; the recordings' gravity 9.81 and porosity 0.38 applied; 3 x 3 factorial x 3 recordings =
# 27 runs + 3 confirmations, 8 min wall on 2 busy cores):
#   regolith_triaxial --set contact.rolling=epsd2 --set youngs_modulus=3.7188e8 \
#     --set confinement.lateral=pressure_membrane --set confinement.axial_measurement=top \
#     --set max_axial_strain=0.06 --calibrate --recordings data/recordings/qhe-triaxial \
#     --param friction=0.5:1.0 --param rolling_friction=0.5:1.0 --levels 3 --processes 2 \
#     --out DIR --material DIR/qhe_triaxial_material.yaml
# -> friction = 0.708, rolling_friction = 0.925 (epsd2); confirmed peak q 44.1 / 91.6 / 192.8 kPa
#    (+10.0 / -9.8 / +2.4 %: inside 10 %, but at its edge), phi = 53.04 deg, c = -1.08 kPa.
#    Strain at peak 2.1 / 2.8 / 2.7 % (measured 0.78 / 1.58 / 2.42 %), residual q 34 / 70 / 154 kPa
#    (measured 7.5 / 43 / 88): the spheres soften less than QH-E's angular grains. The porosity
#    reached is 0.398 / 0.397 / 0.391, not 0.38 (denser than frictionless jamming of this cell).
# What the physics needs: friction alone on spheres stops near 34 deg; rolling resistance gives the
# 52-53 deg. Parallel bonds give cohesion (c = +13 kPa with 30 kPa bond strengths), which RAISES q /
# sigma3 at low stress - the wrong way here: the measured ratios q / sigma3 are 6.4 / 8.1 / 7.5, so
# within 10 % at both 6.25 and 12.5 kPa needs a ratio that rises >= 3.6 % from 6.25 to 12.5 kPa (a
# negative intercept). A constant ratio misses by >= 11.7 %. The rigid servo cylinder (friction 0.75,
# rolling 0.8, youngs_modulus 5e7..4e8 calibrated) gave +14.7 / -0.8 / +5.4 %; the grain stiffness
# moved the peaks little (it moved the strain at peak: 3-5 % at 1e8 Pa, 1.6-2.7 % at 3.7e8 Pa).
# With the flexible membrane (seed 002's boundary) and the load read at the top cap under gravity
# the ratio rises (7.06 -> 7.33), just enough; which of the two causes it was not isolated. The
# margin is within the packing noise: the same answer with run.seed = 2 gives +14.1 / -6.5 / +5.4 %
# (phi = 53.43 deg). phi within 2 deg holds for both seeds; within 10 % at all three holds for seed 1 only.

sample:
  height: 0.14              # m, cell height at the start (seed 002: 140 mm). Default 0.14
  diameter: 0.07            # m, cell diameter (70 mm). Default 0.07
  d_min: 5.0e-3             # m, smallest sphere diameter: uniform number distribution d_min..d_max
  d_max: 7.5e-3             # m (seed 002: 1-1.5 mm; x5 here). d_max < diameter / 4. Default 5e-3, 7.5e-3
  # size_distribution:      # optional SizeDistribution map (world/size_distribution.hpp) instead of d_min/d_max
  #   {type: uniform, units: mm, min: 5, max: 7.5}
  porosity: 0.38            # target porosity of the cell, 1 - solid volume / (pi R^2 H). A target denser
                            # than frictionless random close packing of the cell is not reachable (the
                            # result says what was reached: porosity, and porosity_core one d_max away from
                            # the walls, which is lower: the layers along the walls are loose). Default 0.38
  particles: 0              # number of spheres; 0 = from porosity, cell volume and distribution. Default 0

material:                   # grains
  name: qhe                 # Default qhe
  density: 2645             # kg/m^3, grain density: seed 002's 1640 kg/m^3 bulk at porosity 0.38. Default 2645
  youngs_modulus: 1.0e8     # Pa, Hertz modulus (soft grains for a practical time step). Default 1e8
  poisson_ratio: 0.3        # -. Default 0.3

particle_particle:          # contact/contact_model.hpp, material/material.hpp
  friction: 0.25            # Coulomb friction (seed 002 Table 1: 0.25). Default 0.25
  rolling_friction: 0.0     # rolling resistance coefficient (needs contact.rolling). Default 0
  restitution: 0.5          # normal restitution (dashpot). Default 0.5
  tangential_stiffness_ratio: 1.0
  hysteretic_lambda: 0.001
  surface_energy: 0.0
  adhesive_distance: 0.0
  adhesive_force_fraction: 0.0

platen:                     # particle - loading plate (frictionless, lubricated ends). Default friction 0
  friction: 0.0
  restitution: 0.5

membrane:                   # particle - lateral cylinder (a membrane: frictionless). Default friction 0
  friction: 0.0
  restitution: 0.5

contact:                    # one sub-model per slot (contact/registry.cpp)
  normal: hertz             # Default hertz
  damping: restitution      # Default restitution
  tangential: linear_coulomb   # linear_coulomb: spring K_T = tangential_stiffness_ratio x normal tangent stiffness
                               # and a Coulomb slider, no dashpot (PFC's linear contact) | mindlin_history (its
                               # dashpot shares the Coulomb cap: dense packings come out far too weak at
                               # restitution 0.5). Default linear_coulomb
  rolling: none             # none | epsd2 | linear_spring_limit. Default none
  adhesion: none            # Default none
  bond: none                # none | parallel_bond: bonds (below) between touching pairs after consolidation

bond:                       # linear parallel bond, seed 002 eqs. 1-6 (contact/parallel_bond.hpp); used when
                            # contact.bond = parallel_bond. Defaults are seed 002 Table 1's numbers read as
                            # PFC units (stiffness per area Pa/m, strengths Pa)
  normal_stiffness: 1.0e8   # Pa/m, k_n. Default 1e8
  shear_stiffness: 0.85e8   # Pa/m, k_s. Default 0.85e8
  radius_multiplier: 1.0    # -, bond radius = this x min(R_A, R_B). Default 1
  normal_strength: 1.0e5    # Pa, tensile strength sigma_c (.inf: unbreakable). Default 1e5
  shear_strength: 1.0e5     # Pa, cohesion c of the shear strength tau_c = c - sigma tan(phi). Default 1e5
  friction_angle_deg: 0.0   # deg, phi of the bond's shear strength. Default 0
  moment_factor: 1.0        # -, beta in [0, 1]: share of the moments in the edge stresses. Default 1
  creation_gap: 0.0         # m, pairs with a surface gap up to this are bonded. Default 0 (touching)

confinement:
  confining_stress: 12500   # Pa (seed 002: 6.25, 12.5, 25, 50 kPa; regolith_triaxial --confining). Default 12500
  lateral: servo_cylinder   # servo_cylinder: a rigid frictionless cylinder whose radius is servo-controlled |
                            # pressure_membrane: during shearing, the confining pressure on the outermost
                            # sphere of each cell of an (angle, height) grid (a flexible membrane). Default servo_cylinder
  servo_gain: 0.2           # -, fraction of the stress error the proportional part corrects per step (PFC's
                            # alpha); an integral part (200 steps) removes the lag of a dilating sample. Default 0.2
  servo_max_strain_rate: 2.0  # 1/s, fastest wall motion / sample size. Default 2
  servo_tolerance: 0.02     # -, consolidation ends within half of it; the shear phase warns beyond it. Default 0.02
  gravity: 0.0              # m/s^2 along -z, switched on at consolidation (seed 002's tests: 9.81). Default 0
  membrane_cell: 1.0        # mean diameters, cell edge of the pressure membrane's grid. Default 1
  axial_measurement: mean   # mean: sigma_a from the mean of both plate forces (mid-height under gravity) |
                            # top: from the top plate, where a laboratory rig's load cell sits. Default mean

preparation:
  prep_friction: -1         # friction of the compact phase; < 0 = particle_particle.friction. Higher gives a
                            # looser sample (friction-controlled compaction). Default -1
  initial_scale: 0.72       # -, radii of the random fill / final radii. Default 0.72
  expansion_time: 0.04      # s, frictionless expansion at full rate (slower once contacts form). Default 0.04
  compact_strain_rate: 0.5  # 1/s, fastest radius growth of the radius servo. Default 0.5
  equilibrium_ke_ratio: 1.0e-6  # -, a servo phase ends when the translational kinetic energy per particle /
                            # (sigma3 x mean particle volume) is below this (and the stresses are in tolerance). Default 1e-6
  min_phase_time: 0.01      # s, each servo phase lasts at least this. Default 0.01
  max_phase_time: 0.4       # s, a servo phase ends with a warning after this. Default 0.4

shear:
  axial_strain_rate: 0      # 1/s; 0 = from inertial_number. Default 0
  inertial_number: 1.0e-3   # I = eps_dot d50 sqrt(rho / sigma3) (quasi-static below about 1e-3). Default 1e-3
  max_axial_strain: 0.12    # -, the test ends here. Default 0.12
  output_strain_interval: 0.001  # -, one curve point (stresses averaged over the interval). Default 0.001
  residual_strain_window: 0.02   # -, residual q = mean of q over the last this much strain. Default 0.02

run:
  seed: 1                   # random fill. Default 1
  threads: 1                # OpenMP threads of one test (regolith_triaxial --threads). Default 1
  time_step: 0              # s; 0 = time_step_safety x critical time step (bonds included). Default 0
  time_step_safety: 0.25    # -, in (0, 0.5]. Default 0.25
  progress_interval: 0.01   # s of simulated time between progress callbacks. Default 0.01
  output_dir: ""            # empty: no files (the tool sets it per test with --out). Default ""
