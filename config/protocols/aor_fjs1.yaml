# The angle-of-repose demo of `roslaunch regolith aor.launch`: a heap of the calibrated FJS-1
# stand-in (monodisperse 1.5 mm spheres) poured through seed 000's lifted funnel, measured as
# seed 001 measures a pile. Also a protocol file for the command line:
#   build/devel/lib/regolith/regolith_aor config/protocols/aor_fjs1.yaml --out out/aor_fjs1
#
# The material is the answer of the calibration against data/recordings/fjs1-aor (FJS-1, 40.9 +-
# 1.17 deg at 1 g; bench/results/fjs1_aor/: friction 0.713 and rolling friction 0.652 from a 3 x 3
# factorial design with a quadratic response surface, R^2 0.969; confirmation runs 41.75, 38.74 and
# 40.34 deg). Elastic and damping values are seed 001's Table 1 / 2 (JSC-1A), which the
# calibration kept. With spheres, the rolling resistance stands in for the grain shape.
# Every key is documented in config/protocols/aor.yaml.
method: funnel_lifted      # the outlet is kept lift_gap_diameters above the pile tip (seed 000)
geometry:
  funnel_outlet_diameter: 0.010   # m, 6.7 particle diameters
  funnel_top_diameter: 0.040
  funnel_cone_height: 0.030
  funnel_cylinder_height: 0.020
  funnel_height: 0.040
  lift_gap_diameters: 4
  plate_diameter: 0.10
  cylinder_diameter: 0.030
  cylinder_height: 0.060
  lift_speed: 0.05
particles:
  count: 3000
  d50: 1.5e-3
  shape: sphere
  fill_method: lattice
  fill_max_volume_fraction: 0.5
material:
  name: fjs1_spheres_calibrated
  density: 2900
  youngs_modulus: 45.0e6
  poisson_ratio: 0.5
wall_material:
  name: steel
  density: 7850
  youngs_modulus: 200.0e9
  poisson_ratio: 0.3
contact:
  normal: hertz
  damping: seed001
  tangential: linear_coulomb
  rolling: linear_spring_limit
  adhesion: none
  bond: none
particle_particle:
  restitution: 0.2
  friction: 0.713           # calibrated (bench/results/fjs1_aor/material.yaml)
  rolling_friction: 0.652   # calibrated
  tangential_stiffness_ratio: 1.0
  hysteretic_lambda: 0.001
  surface_energy: 0.0
  adhesive_distance: 1.0e-4
  adhesive_force_fraction: 0.2
particle_wall:
  restitution: 0.3
  friction: 0.7
  rolling_friction: 0.2
  tangential_stiffness_ratio: 1.0
  hysteretic_lambda: 0.001
  surface_energy: 0.0
  adhesive_distance: 1.0e-4
  adhesive_force_fraction: 0.0
gravity: 9.81
run:
  seed: 1
  threads: 2                # both cores of a small machine; a fixed count gives the same bits
  time_step: 0
  time_step_safety: 0.2
  settle_ke_per_particle: 1.0e-9
  stop_ke_per_particle: 1.0e-9
  min_settle_time: 0.05
  stall_time: 0.2
  max_time: 10
  check_interval: 0.002
  progress_interval: 0.01
measure:
  num_sections: 36
  section_half_thickness_d50: 1.5
  # A 3000-sphere heap stands about 11 d50 high: seed 001's 10 d50 crops would leave no fit band.
  # 3 d50 off the top and the bottom leave the middle 45 % of the slope, and bins of half a
  # diameter give every side about ten surface points there, so all 72 half-sections are fitted.
  # With 1 d50 bins and 3.5 d50 crops, half the sides have fewer than min_points_per_side points
  # and are skipped, and this heap reads 39.9 instead of 43.0 deg; the calibration's runs were
  # measured with 1 d50 bins and crops reduced to 3.9 d50, a band at least as narrow.
  bin_width_d50: 0.5
  crop_top_d50: 3.0
  crop_bottom_d50: 3.0
  min_fit_fraction: 0.3333333333333333
  welsch_c: 2.9846
  max_iterations: 50
  tolerance: 1.0e-10
  min_points_per_side: 5
output:
  dir: ""
  vtk_interval: 0
