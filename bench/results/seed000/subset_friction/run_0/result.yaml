ok: true
error: ""
angle_deg: 30.637038613624966
angle_std_deg: 0.84560743902076652
particles: 5018
simulated_time: 0.44400216010098309
wall_time: 1133.2627341970001
steps: 298590
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 69 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 30.637038613624966
  angle_of_repose_std_deg: 0.84560743902076652
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.31400152763789052
  funnel_outlet_height_m: 0.010566562883269244
  kinetic_energy_per_particle_j: 8.1008708896362332e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0065930333804684839
  pile_radius_m: 0.011453750080225681
  profile_angle_deg: .nan
  settle_end_time_s: 0.11600056435036672
  sides_fitted: 3
  simulated_time_s: 0.44400216010098309
  steps: 298590
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 1133.2627341970001
measurement:
  mean_deg: 30.637038613624966
  std_deg: 0.84560743902076652
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0065930333804684839
  pile_height_m: 0.0065930333804684839
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0045930333804684838
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 3
  n_sides_skipped: 69
  representative_section: 24
  representative_azimuth_rad: 2.0943951023931953
  side_angles_deg: [29.740473547827097, 31.420254353328492, 30.750387939719307]
  warnings:
    - "69 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.57132652626624048, intercept_m: 0.0075319430275918994, angle_deg: 29.740473547827097, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.61088792982939644, intercept_m: 0.0077490056900088476, angle_deg: 31.420254353328492, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.59494664893898319, intercept_m: 0.0076122373328999047, angle_deg: 30.750387939719307, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
  profile:
    - [0.00050000000000000001, 0.0060140904167104306]
    - [0.0015, 0.0062520045346774406]
    - [0.0025000000000000001, 0.0064331676824939017]
    - [0.0035000000000000001, 0.0062334474950126997]
    - [0.0045000000000000005, 0.0055635639430561485]
    - [0.0054999999999999997, 0.0049461743451256071]
    - [0.0065000000000000006, 0.0040502211398298505]
    - [0.0074999999999999997, 0.0034929397666926629]
    - [0.0085000000000000006, 0.0027526411091336549]
    - [0.0094999999999999998, 0.0019720072159976152]
    - [0.010500000000000001, 0.0012509218553079864]
    - [0.0115, 0.00093624527022385723]
    - [0.012500000000000001, 0.00079048962063649425]
