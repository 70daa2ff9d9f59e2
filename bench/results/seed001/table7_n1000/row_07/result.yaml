ok: true
error: ""
angle_deg: 17.430242095063551
angle_std_deg: 1.4722320237535327
particles: 983
simulated_time: 0.45128644368945758
wall_time: 137.797490805
steps: 65992
warnings:
  - "measurement: pile height 0.006706 m = 4.47 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 1.49 d50 + bottom 1.49 d50"
  - "measurement: 70 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 17.430242095063551
  angle_of_repose_std_deg: 1.4722320237535327
  crop_bottom_m: 0.0022351880594957537
  crop_reduced: 1
  crop_top_m: 0.0022351880594957537
  discharge_end_time_s: 0.36941589417061105
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 6.6396330122157316e-10
  particles_in_funnel: 0
  particles_in_pile: 983
  particles_lost: 17
  pile_height_m: 0.0067055641784872604
  pile_mass_kg: 0.0050376027248934209
  pile_radius_m: 0.028596671321028284
  profile_angle_deg: .nan
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 2
  simulated_time_s: 0.45128644368945758
  steps: 65992
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 137.797490805
measurement:
  mean_deg: 17.430242095063551
  std_deg: 1.4722320237535327
  profile_angle_deg: .nan
  d50_m: 0.0015
  apex_z_m: 0.0067055641784872604
  pile_height_m: 0.0067055641784872604
  crop_top_m: 0.0022351880594957537
  crop_bottom_m: 0.0022351880594957537
  fit_z_min_m: 0.0022351880594957537
  fit_z_max_m: 0.0044703761189915066
  crop_reduced: true
  n_particles: 983
  n_particles_above_plate: 983
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 2
  n_sides_skipped: 70
  representative_section: 7
  representative_azimuth_rad: 0.6108652381980153
  side_angles_deg: [18.471267342539669, 16.389216847587434]
  warnings:
    - pile height 0.006706 m = 4.47 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 1.49 d50 + bottom 1.49 d50
    - "70 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.33403779088186991, intercept_m: 0.007317464230357818, angle_deg: 18.471267342539669, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.29411151276545333, intercept_m: 0.0073250285459995988, angle_deg: 16.389216847587434, r_min_m: 0.00975, r_max_m: 0.01575, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
  profile:
    - [0.00075000000000000002, 0.0056913989706271709]
    - [0.0022500000000000003, 0.0055157701871313613]
    - [0.0037499999999999999, 0.0059872126139795308]
    - [0.0052500000000000003, 0.0055595678694421316]
    - [0.0067499999999999999, 0.005873858328252185]
    - [0.0082500000000000004, 0.0052216580155679962]
    - [0.00975, 0.0049308875908837518]
    - [0.01125, 0.0043971228644194438]
    - [0.012750000000000001, 0.0036621848816885275]
    - [0.014250000000000001, 0.0027238033134004782]
    - [0.01575, 0.0018479311258005381]
    - [0.018749999999999999, 0.0014999192369728295]
    - [0.020250000000000001, 0.001499919186398975]
