ok: true
error: ""
angle_deg: 37.667688938033642
angle_std_deg: 1.1987425562780303
particles: 5018
simulated_time: 0.45000218929158736
wall_time: 466.30217641899998
steps: 302625
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 65 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 37.667688938033642
  angle_of_repose_std_deg: 1.1987425562780303
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.2960014400660777
  funnel_outlet_height_m: 0.010671227138920946
  kinetic_energy_per_particle_j: 7.7745690374716488e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0074236146782874005
  pile_radius_m: 0.010410100549037304
  profile_angle_deg: .nan
  settle_end_time_s: 0.094000457318356379
  sides_fitted: 7
  simulated_time_s: 0.45000218929158736
  steps: 302625
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 466.30217641899998
measurement:
  mean_deg: 37.667688938033642
  std_deg: 1.1987425562780303
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0074236146782874005
  pile_height_m: 0.0074236146782874005
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0054236146782874004
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 7
  n_sides_skipped: 65
  representative_section: 2
  representative_azimuth_rad: 0.17453292519943295
  side_angles_deg: [37.680456224539611, 35.610954351025768, 37.139521588866195, 38.07919921333766, 37.140305455033975, 38.849745007489091, 39.173640725943223]
  warnings:
    - "65 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.77234311137373202, intercept_m: 0.0092085709042978373, angle_deg: 37.680456224539611, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.71621890734102656, intercept_m: 0.0086990503935174841, angle_deg: 35.610954351025768, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.75737894992549637, intercept_m: 0.0090482457228964145, angle_deg: 37.139521588866195, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.78351407960821462, intercept_m: 0.0091328367194236423, angle_deg: 38.07919921333766, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.75740047895474782, intercept_m: 0.0090086627466368502, angle_deg: 37.140305455033975, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.80545111202838693, intercept_m: 0.0094352385919634057, angle_deg: 38.849745007489091, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.81481431401845272, intercept_m: 0.0095038631478321107, angle_deg: 39.173640725943223, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
  profile:
    - [0.00050000000000000001, 0.0071351925859859371]
    - [0.0015, 0.0070299962084511176]
    - [0.0025000000000000001, 0.0069086557609542559]
    - [0.0035000000000000001, 0.0064932405958598241]
    - [0.0045000000000000005, 0.0060100524617391505]
    - [0.0054999999999999997, 0.0052087010658176522]
    - [0.0065000000000000006, 0.0041450185119862063]
    - [0.0074999999999999997, 0.0032346313179927957]
    - [0.0085000000000000006, 0.0022411864913877582]
    - [0.0094999999999999998, 0.0016816629131705171]
    - [0.010500000000000001, 0.00099773661499992072]
    - [0.0115, 0.00085252894536029945]
    - [0.012500000000000001, 0.00085207477756138949]
