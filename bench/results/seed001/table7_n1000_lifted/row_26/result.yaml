ok: false
error: "measurement: measure_angle_of_repose: no side could be fitted (pile height 0.006645 m, fit band 0.001477 .. 0.003692 m)"
angle_deg: 0
angle_std_deg: 0
particles: 3
simulated_time: 0.29952640067891279
wall_time: 50.733015614000003
steps: 43800
warnings:
  - "997 particles stayed in the funnel (the flow stopped: the pile reached the outlet or the grains arched)"
metrics:
  discharge_end_time_s: 0.29553271533653003
  funnel_outlet_height_m: 0.0060000000000000001
  kinetic_energy_per_particle_j: 2.2255016637666788e-13
  particles_in_funnel: 997
  particles_in_pile: 3
  particles_lost: 0
  pile_mass_kg: 1.5374169048505052e-05
  pile_radius_m: 0.0041728902434906377
  settle_end_time_s: 0.053914752122237598
  simulated_time_s: 0.29952640067891279
  steps: 43800
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 50.733015614000003
measurement:
  mean_deg: 0
  std_deg: 0
  profile_angle_deg: 0
  d50_m: 0
  apex_z_m: 0
  pile_height_m: 0
  crop_top_m: 0
  crop_bottom_m: 0
  fit_z_min_m: 0
  fit_z_max_m: 0
  crop_reduced: false
  n_particles: 0
  n_particles_above_plate: 0
  n_sections: 0
  n_sides_total: 0
  n_sides_fitted: 0
  n_sides_skipped: 0
  representative_section: -1
  representative_azimuth_rad: 0
  side_angles_deg: []
  warnings:
    []
  sides:
    []
  profile:
    []
