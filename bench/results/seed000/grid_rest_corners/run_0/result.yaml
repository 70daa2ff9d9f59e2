ok: true
error: ""
angle_deg: 37.304503269825865
angle_std_deg: 4.2004322434276791
particles: 5018
simulated_time: 0.43400211144997597
wall_time: 285.12292996600002
steps: 291865
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 53 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 37.304503269825865
  angle_of_repose_std_deg: 4.2004322434276791
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.3040014789868834
  funnel_outlet_height_m: 0.01093575097639196
  kinetic_energy_per_particle_j: 9.516355670280809e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0074811893274013049
  pile_radius_m: 0.010364839003035569
  profile_angle_deg: .nan
  settle_end_time_s: 0.09200044758817362
  sides_fitted: 19
  simulated_time_s: 0.43400211144997597
  steps: 291865
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 285.12292996600002
measurement:
  mean_deg: 37.304503269825865
  std_deg: 4.2004322434276791
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0074811893274013049
  pile_height_m: 0.0074811893274013049
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0054811893274013049
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 19
  n_sides_skipped: 53
  representative_section: 3
  representative_azimuth_rad: 0.26179938779914941
  side_angles_deg: [36.47265085380225, 36.47265085380225, 38.359263907554315, 39.032786019807233, 41.582848761301243, 41.495883293805875, 42.436360288026052, 39.304839222632737, 36.058797269356333, 34.919345496208749, 32.541333763489561, 26.880539034065297, 30.505953749737145, 33.68925938300896, 36.213890566449258, 40.697213153740655, 40.625776199368794, 41.280810023572421, 40.215360286962309]
  warnings:
    - "53 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.73922264328278664, intercept_m: 0.0091401321299677159, angle_deg: 36.47265085380225, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 23, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.73922264328278664, intercept_m: 0.0091401321299677159, angle_deg: 36.47265085380225, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 23, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.7914332698069898, intercept_m: 0.0094872115507992384, angle_deg: 38.359263907554315, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 21, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.81073193251575615, intercept_m: 0.0097303696847474141, angle_deg: 39.032786019807233, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.88730637954716995, intercept_m: 0.010068867651639156, angle_deg: 41.582848761301243, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.88459718277721344, intercept_m: 0.010045320026855965, angle_deg: 41.495883293805875, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.91428989586616438, intercept_m: 0.01058959994601834, angle_deg: 42.436360288026052, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.81863156846382712, intercept_m: 0.0095355540100434504, angle_deg: 39.304839222632737, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.72811160159029242, intercept_m: 0.0088970013707699268, angle_deg: 36.058797269356333, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.69811174042224844, intercept_m: 0.008846085190111385, angle_deg: 34.919345496208749, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.63808492807909512, intercept_m: 0.0082241249141702839, angle_deg: 32.541333763489561, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.50690194918026588, intercept_m: 0.007344467311380048, angle_deg: 26.880539034065297, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.58918499247606471, intercept_m: 0.0079326117271545371, angle_deg: 30.505953749737145, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 27, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.66664629332227476, intercept_m: 0.0083591421671693356, angle_deg: 33.68925938300896, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 6, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.73226172753517982, intercept_m: 0.0088291269706343555, angle_deg: 36.213890566449258, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.86005107321788954, intercept_m: 0.010055745514816224, angle_deg: 40.697213153740655, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 22, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.85788433521910679, intercept_m: 0.0098483507987500839, angle_deg: 40.625776199368794, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 17, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.87792821469215843, intercept_m: 0.0099144808407670721, angle_deg: 41.280810023572421, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.84552516213852358, intercept_m: 0.0098109057957151222, angle_deg: 40.215360286962309, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
  profile:
    - [0.00050000000000000001, 0.0072477972717728094]
    - [0.0015, 0.007187265999723717]
    - [0.0025000000000000001, 0.007278800927018418]
    - [0.0035000000000000001, 0.0066195001807025297]
    - [0.0045000000000000005, 0.0059916934029458861]
    - [0.0054999999999999997, 0.0052398738135742955]
    - [0.0065000000000000006, 0.004287164459706571]
    - [0.0074999999999999997, 0.0035909789711050522]
    - [0.0085000000000000006, 0.0024036930709733831]
    - [0.0094999999999999998, 0.0015941393715700261]
    - [0.010500000000000001, 0.0010094575442695065]
    - [0.0115, 0.00073981441958456153]
    - [0.012500000000000001, 0.00068509233590629019]
