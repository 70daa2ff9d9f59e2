ok: false
error: "the funnel clogged: 962 of 1000 particles stayed in it while the pile tip is 4.492 d50 below the outlet (grains arched over the outlet: widen geometry.funnel_outlet_diameter or lower the rolling/static friction)"
angle_deg: 0
angle_std_deg: 0
particles: 38
simulated_time: 0.3833937928689507
wall_time: 22.720618495
steps: 56064
warnings:
  - "962 particles stayed in the funnel (the flow stopped: the pile reached the outlet or the grains arched)"
metrics:
  discharge_end_time_s: 0.37940010752656794
  funnel_outlet_height_m: 0.0098955880476610334
  kinetic_energy_per_particle_j: 1.1466937623074385e-13
  particles_in_funnel: 962
  particles_in_pile: 38
  particles_lost: 0
  pile_mass_kg: 0.00019473947461439738
  pile_radius_m: 0.0050714804952599751
  settle_end_time_s: 0.053914752122237598
  simulated_time_s: 0.3833937928689507
  steps: 56064
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 22.720618495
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
