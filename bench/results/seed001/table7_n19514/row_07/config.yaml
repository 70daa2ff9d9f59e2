method: funnel
geometry:
  funnel_outlet_diameter: 0.01
  funnel_top_diameter: 0.04
  funnel_cone_height: 0.03
  funnel_cylinder_height: 0.02
  funnel_height: 0.04
  lift_gap_diameters: 4
  plate_diameter: 0.1
  cylinder_diameter: 0.03
  cylinder_height: 0.06
  lift_speed: 0.05
particles:
  count: 19514
  d50: 0.0015
  shape: sphere
  fill_method: lattice
  fill_max_volume_fraction: 0.5
material: {name: jsc1a, density: 2900, youngs_modulus: 4.5e+07, poisson_ratio: 0.5}
wall_material: {name: steel, density: 7850, youngs_modulus: 2.0e+11, poisson_ratio: 0.3}
contact:
  normal: hertz
  damping: seed001
  tangential: linear_coulomb
  rolling: linear_spring_limit
  adhesion: weight_fraction
  bond: none
particle_particle: {restitution: 0.34, friction: 0.2, rolling_friction: 0.68, tangential_stiffness_ratio: 0.52, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 0.0011, adhesive_force_fraction: 0.16}
particle_wall: {restitution: 0.3, friction: 0.7, rolling_friction: 0.2, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 1.0e-04, adhesive_force_fraction: 0}
gravity: 9.81
run:
  seed: 1
  threads: 2
  time_step: 0
  time_step_safety: 0.2
  settle_ke_per_particle: 1.0e-09
  stop_ke_per_particle: 1.0e-09
  min_settle_time: 0.05
  stall_time: 0.2
  max_time: 4
  check_interval: 0.002
  progress_interval: 0.01
measure:
  num_sections: 36
  section_half_thickness_d50: 1.5
  bin_width_d50: 1
  crop_top_d50: 10
  crop_bottom_d50: 10
  min_fit_fraction: 0.3333333333333333
  welsch_c: 2.9846
  max_iterations: 50
  tolerance: 1.0e-10
  min_points_per_side: 5
output:
  dir: bench/results/seed001/table7_n19514/row_07
  vtk_interval: 0
