ok: false
error: "the funnel clogged: 937 of 998 particles stayed in it while the pile tip is 25.34 d50 below the outlet (grains arched over the outlet: widen geometry.funnel_outlet_diameter or lower the rolling/static friction)"
angle_deg: 0
angle_std_deg: 0
particles: 61
simulated_time: 0.32348851273320933
wall_time: 106.471874989
steps: 47304
warnings:
  - "937 particles stayed in the funnel (the flow stopped: the pile reached the outlet or the grains arched)"
metrics:
  discharge_end_time_s: 0.31949482739082657
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 3.0416445106885956e-10
  particles_in_funnel: 937
  particles_in_pile: 61
  particles_lost: 1
  pile_mass_kg: 0.00031260810398626911
  pile_radius_m: 0.03843642502070229
  settle_end_time_s: 0.053914752122237598
  simulated_time_s: 0.32348851273320933
  steps: 47304
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 106.471874989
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
