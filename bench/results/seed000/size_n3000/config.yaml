method: funnel_lifted
geometry:
  funnel_outlet_diameter: 0.008
  funnel_top_diameter: 0.03
  funnel_cone_height: 0.022
  funnel_cylinder_height: 0.015
  funnel_height: 0.04
  lift_gap_diameters: 5
  plate_diameter: 0.08
  cylinder_diameter: 0.03
  cylinder_height: 0.06
  lift_speed: 0.05
particles:
  count: 3000
  d50: 0.001
  shape: config/protocols/../clumps/fjs1_mix.yaml
  fill_method: lattice
  fill_max_volume_fraction: 0.5
material: {name: fjs1_seed000, density: 1360, youngs_modulus: 42500000, poisson_ratio: 0.25}
wall_material: {name: steel, density: 7850, youngs_modulus: 2.0e+11, poisson_ratio: 0.3}
contact:
  normal: hertz
  damping: restitution
  tangential: mindlin_history
  rolling: epsd2
  adhesion: jkr
  bond: none
particle_particle: {restitution: 0.5, friction: 0.4, rolling_friction: 0.01, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0.01, adhesive_distance: 1.0e-04, adhesive_force_fraction: 0.2}
particle_wall: {restitution: 0.5, friction: 0.4, rolling_friction: 0.01, tangential_stiffness_ratio: 1, hysteretic_lambda: 0.001, surface_energy: 0, adhesive_distance: 1.0e-04, adhesive_force_fraction: 0}
gravity: 9.81
run:
  seed: 1
  threads: 1
  time_step: 0
  time_step_safety: 0.2
  settle_ke_per_particle: 1.0e-11
  stop_ke_per_particle: 1.0e-11
  min_settle_time: 0.05
  stall_time: 0.2
  max_time: 8
  check_interval: 0.002
  progress_interval: 0.01
measure:
  num_sections: 36
  section_half_thickness_d50: 1.5
  bin_width_d50: 1
  crop_top_d50: 2
  crop_bottom_d50: 2
  min_fit_fraction: 0.3333333333333333
  welsch_c: 2.9846
  max_iterations: 50
  tolerance: 1.0e-10
  min_points_per_side: 5
output:
  dir: OUT
  vtk_interval: 0
