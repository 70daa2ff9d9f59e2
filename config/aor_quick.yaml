# The quick angle-of-repose test of calibration_node, loaded into ~aor by
# `roslaunch regolith aor.launch quick:=true` (and by triaxial.launch, whose /run_aor and combined
# /calibrate use it): 1000 soft 1 mm spheres in a 12 mm lifted cylinder, about 10 s on one core.
# It is a test of the machinery (the rostests use it), not a measurement: the pile is only a few
# grains high, so its angle scatters by several degrees and the measurement warns about it.
# Keys as the aor: section of config/calibration.yaml.
method: cylinder_lift
particles: 1000
d50: 0.001                 # m, sphere diameter
gravity: 9.81              # m/s^2
seed: 1
threads: 1
max_time: 2.0              # s of simulated time before a run stops with a warning
geometry:
  cylinder_diameter: 0.012
  cylinder_height: 0.03
  lift_speed: 0.1          # m/s
  plate_diameter: 0.06
measure:
  crop_top_d50: 2          # the small pile cannot afford seed 001's 10 d50 crops
  crop_bottom_d50: 1
  bin_width_d50: 0.5       # radial bins of the surface profile (protocol default 1)
parameters:
  youngs_modulus: 5.0e+6   # Pa: soft particles allow a large time step (quick, not FJS-1's stiffness)
  friction: 0.4            # particle-particle static friction
  rolling_friction: 0.08
