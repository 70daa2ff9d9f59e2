ok: true
error: ""
angle_deg: 20.757236840845792
angle_std_deg: 2.6615070525715949
particles: 5018
simulated_time: 0.27400133303386204
wall_time: 133.571852076
steps: 184265
warnings:
  - "measurement: pile height 0.005019 m = 5.02 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.67 d50 + bottom 1.67 d50"
  - "measurement: 52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 20.757236840845792
  angle_of_repose_std_deg: 2.6615070525715949
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.0016729080323584422
  crop_reduced: 1
  crop_top_m: 0.0016729080323584422
  discharge_end_time_s: 0.122000593540915
  funnel_outlet_height_m: 0.0061000053515928177
  kinetic_energy_per_particle_j: 9.2571139267631978e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0050187240970753257
  pile_radius_m: 0.013980389190349855
  profile_angle_deg: .nan
  settle_end_time_s: 0.068000330825980518
  sides_fitted: 20
  simulated_time_s: 0.27400133303386204
  steps: 184265
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 133.571852076
measurement:
  mean_deg: 20.757236840845792
  std_deg: 2.6615070525715949
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0050187240970753257
  pile_height_m: 0.0050187240970753257
  crop_top_m: 0.0016729080323584422
  crop_bottom_m: 0.0016729080323584422
  fit_z_min_m: 0.0016729080323584422
  fit_z_max_m: 0.0033458160647168835
  crop_reduced: true
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 20
  n_sides_skipped: 52
  representative_section: 28
  representative_azimuth_rad: 2.4434609527920612
  side_angles_deg: [19.123728281765839, 15.849234830105328, 18.681624138005571, 22.538207933420402, 15.750661407983282, 16.952686959519678, 22.860492294913609, 22.363491797634541, 21.666149433876544, 22.537385530950992, 21.537212642790156, 21.760200804367329, 17.355154228592074, 21.126733574364323, 22.855211222742398, 19.478915216957958, 20.880257206735802, 23.942463104063364, 23.942463104063364, 23.942463104063364]
  warnings:
    - pile height 0.005019 m = 5.02 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.67 d50 + bottom 1.67 d50
    - "52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.34674490988298279, intercept_m: 0.0055414058226746716, angle_deg: 19.123728281765839, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.28389982047873641, intercept_m: 0.0049427221363782092, angle_deg: 15.849234830105328, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.3381239005711385, intercept_m: 0.0055115524496136947, angle_deg: 18.681624138005571, r_min_m: 0.0015, r_max_m: 0.0155, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.41499504668824294, intercept_m: 0.0060659514575339942, angle_deg: 22.538207933420402, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 32, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.28204163028458512, intercept_m: 0.0048451045445210847, angle_deg: 15.750661407983282, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.30482795522449041, intercept_m: 0.0051668917954797149, angle_deg: 16.952686959519678, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.42160419674704197, intercept_m: 0.0062677781204599188, angle_deg: 22.860492294913609, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.41142501605252368, intercept_m: 0.0062564934347040897, angle_deg: 22.363491797634541, r_min_m: 0.0045000000000000005, r_max_m: 0.012500000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.39726412779935344, intercept_m: 0.0060441192869344776, angle_deg: 21.666149433876544, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.41497822116253319, intercept_m: 0.0062459637302254368, angle_deg: 22.537385530950992, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.39466092820697679, intercept_m: 0.0060353276889895486, angle_deg: 21.537212642790156, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.39916593627870028, intercept_m: 0.0059998300488627405, angle_deg: 21.760200804367329, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.31252164054196585, intercept_m: 0.0053267808545816812, angle_deg: 17.355154228592074, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 5, iterations: 17, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.38640404365524911, intercept_m: 0.0058795593082743847, angle_deg: 21.126733574364323, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 20, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.42149564526822181, intercept_m: 0.0059917494770771905, angle_deg: 22.855211222742398, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 3, iterations: 8, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.35370448054149134, intercept_m: 0.0054442321217384876, angle_deg: 19.478915216957958, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 17, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.38146809667894643, intercept_m: 0.0056442290271946083, angle_deg: 20.880257206735802, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.44402595159111768, intercept_m: 0.0062211295479715307, angle_deg: 23.942463104063364, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.44402595159111768, intercept_m: 0.0062211295479715307, angle_deg: 23.942463104063364, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.44402595159111768, intercept_m: 0.0062211295479715307, angle_deg: 23.942463104063364, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
  profile:
    - [0.00050000000000000001, 0.0043284188517518094]
    - [0.0015, 0.0043914681430446498]
    - [0.0025000000000000001, 0.004517184522812751]
    - [0.0035000000000000001, 0.0046164627156726539]
    - [0.0045000000000000005, 0.0045843915597695278]
    - [0.0054999999999999997, 0.0042377846164300074]
    - [0.0065000000000000006, 0.0034282564002641566]
    - [0.0074999999999999997, 0.0031355764021751453]
    - [0.0085000000000000006, 0.0026878619984419504]
    - [0.0094999999999999998, 0.0022543481730819765]
    - [0.010500000000000001, 0.0017051827808185474]
    - [0.0115, 0.0013364722861928893]
    - [0.012500000000000001, 0.00094430499050522252]
    - [0.0135, 0.00086279297156873923]
    - [0.014500000000000001, 0.00074611226620628927]
    - [0.0155, 0.00081453528075465164]
    - [0.016500000000000001, 0.00069549546671759184]
