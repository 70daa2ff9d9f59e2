ok: false
error: "measurement: no particles on the plate"
angle_deg: 0
angle_std_deg: 0
particles: 0
simulated_time: 0.25958954725508521
wall_time: 26.377712345999999
steps: 37960
warnings:
  - "1000 particles stayed in the funnel (the flow stopped: the pile reached the outlet or the grains arched)"
metrics:
  discharge_end_time_s: 0.25559586191270245
  funnel_outlet_height_m: 0.0060000000000000001
  kinetic_energy_per_particle_j: 4.8934070179703667e-13
  particles_in_funnel: 1000
  particles_in_pile: 0
  particles_lost: 0
  pile_mass_kg: 0
  settle_end_time_s: 0.053914752122237598
  simulated_time_s: 0.25958954725508521
  steps: 37960
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 26.377712345999999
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
