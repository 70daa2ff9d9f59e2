ok: true
error: ""
angle_deg: 26.35716565569475
angle_std_deg: 0.29119815876753086
particles: 5051
simulated_time: 0.50200244227682433
wall_time: 218.68482689999999
steps: 337595
warnings:
  - "measurement: pile height 0.005458 m = 5.46 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.82 d50 + bottom 1.82 d50"
  - "measurement: 70 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 26.35716565569475
  angle_of_repose_std_deg: 0.29119815876753086
  clumps_fjs1_elongated: 244
  clumps_fjs1_flat: 259
  clumps_fjs1_general: 253
  clumps_fjs1_sphere_like: 244
  crop_bottom_m: 0.0018192005552395021
  crop_reduced: 1
  crop_top_m: 0.0018192005552395021
  discharge_end_time_s: 0.26400128438285492
  funnel_outlet_height_m: 0.0085000170278033502
  kinetic_energy_per_particle_j: 9.7322328603376522e-12
  particles_in_funnel: 0
  particles_in_pile: 5051
  particles_lost: 0
  pile_height_m: 0.0054576016657185058
  pile_radius_m: 0.012831809868558235
  profile_angle_deg: .nan
  settle_end_time_s: 0.14000068111241984
  sides_fitted: 2
  simulated_time_s: 0.50200244227682433
  steps: 337595
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 218.68482689999999
measurement:
  mean_deg: 26.35716565569475
  std_deg: 0.29119815876753086
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0054576016657185058
  pile_height_m: 0.0054576016657185058
  crop_top_m: 0.0018192005552395021
  crop_bottom_m: 0.0018192005552395021
  fit_z_min_m: 0.0018192005552395021
  fit_z_max_m: 0.0036384011104790039
  crop_reduced: true
  n_particles: 5051
  n_particles_above_plate: 5051
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 2
  n_sides_skipped: 70
  representative_section: 35
  representative_azimuth_rad: 3.0543261909900767
  side_angles_deg: [26.56307384842831, 26.151257462961194]
  warnings:
    - pile height 0.005458 m = 5.46 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.82 d50 + bottom 1.82 d50
    - "70 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.49995686212518253, intercept_m: 0.0075551602683010515, angle_deg: 26.56307384842831, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.49100474732774019, intercept_m: 0.0074265111578118576, angle_deg: 26.151257462961194, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
  profile:
    - [0.00050000000000000001, 0.0045611922433325463]
    - [0.0015, 0.0044507283386829074]
    - [0.0025000000000000001, 0.0049184988851771723]
    - [0.0035000000000000001, 0.0050612909043198477]
    - [0.0045000000000000005, 0.0049874976595796171]
    - [0.0054999999999999997, 0.0046716396573472877]
    - [0.0065000000000000006, 0.0042943710064810674]
    - [0.0074999999999999997, 0.0038383306063767197]
    - [0.0085000000000000006, 0.0033661279782915992]
    - [0.0094999999999999998, 0.0029896921321553101]
    - [0.010500000000000001, 0.0022823461477360866]
    - [0.0115, 0.0014141289615432601]
    - [0.012500000000000001, 0.00092533338548278434]
    - [0.0135, 0.00080004978767895109]
    - [0.0155, 0.0009054283009284111]
