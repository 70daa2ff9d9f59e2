ok: true
error: ""
angle_deg: 35.097992216654376
angle_std_deg: 4.1729862740521195
particles: 5051
simulated_time: 0.45800222821239306
wall_time: 337.130209213
steps: 308005
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 30 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 35.097992216654376
  angle_of_repose_std_deg: 4.1729862740521195
  clumps_fjs1_elongated: 244
  clumps_fjs1_flat: 259
  clumps_fjs1_general: 253
  clumps_fjs1_sphere_like: 244
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.30800149844728625
  funnel_outlet_height_m: 0.011042526064228628
  kinetic_energy_per_particle_j: 8.7552240857476521e-12
  particles_in_funnel: 0
  particles_in_pile: 5051
  particles_lost: 0
  pile_height_m: 0.0075907519188173058
  pile_radius_m: 0.01156404892154587
  profile_angle_deg: .nan
  settle_end_time_s: 0.10200049623908741
  sides_fitted: 42
  simulated_time_s: 0.45800222821239306
  steps: 308005
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 337.130209213
measurement:
  mean_deg: 35.097992216654376
  std_deg: 4.1729862740521195
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0075907519188173058
  pile_height_m: 0.0075907519188173058
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0055907519188173058
  crop_reduced: false
  n_particles: 5051
  n_particles_above_plate: 5051
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 42
  n_sides_skipped: 30
  representative_section: 27
  representative_azimuth_rad: 2.3561944901923448
  side_angles_deg: [35.932173248953184, 36.965775300671453, 36.732460833080324, 33.379534822533913, 38.017677253266882, 28.164979444233158, 39.505080168948837, 30.72111380431037, 41.648608263752067, 28.927090707404332, 38.819481216253259, 34.812845460139648, 37.033578056881645, 33.896043809356634, 34.362585041435537, 33.295444161404333, 33.279475589401891, 33.73773144858847, 35.183141877714533, 35.128596494545469, 35.676029904878206, 32.06250136982522, 30.919014276150449, 41.020532471219219, 30.444275916642283, 35.366695727087915, 30.029297994231491, 35.456483850987752, 31.225085936966014, 35.200435040671159, 36.05378307899089, 36.259607898932089, 30.307695522750191, 38.544722336238692, 32.294988225741911, 35.902651454478537, 37.10142126539975, 28.817451085657595, 45.975134737528727, 29.385612423439778, 44.237300397822167, 42.291535180967664]
  warnings:
    - "30 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.72473539579148027, intercept_m: 0.0089225075608693402, angle_deg: 35.932173248953184, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.75261794548927796, intercept_m: 0.0091995118737061496, angle_deg: 36.965775300671453, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.74625871590756365, intercept_m: 0.0092874039703614662, angle_deg: 36.732460833080324, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.65886614905310659, intercept_m: 0.0085555227183206489, angle_deg: 33.379534822533913, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 37, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.78178259925582594, intercept_m: 0.0093339584329011072, angle_deg: 38.017677253266882, r_min_m: 0.0035000000000000001, r_max_m: 0.010500000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.53540859898673709, intercept_m: 0.0078287966600628246, angle_deg: 28.164979444233158, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.82448531340599995, intercept_m: 0.0097071234721740288, angle_deg: 39.505080168948837, r_min_m: 0.0035000000000000001, r_max_m: 0.010500000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.59425507947675626, intercept_m: 0.0082075691354004526, angle_deg: 30.72111380431037, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 17, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.88935980574545603, intercept_m: 0.010034061958891801, angle_deg: 41.648608263752067, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 24, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.55264672719709862, intercept_m: 0.0079294292031175263, angle_deg: 28.927090707404332, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.80458060713881963, intercept_m: 0.0091829404930486216, angle_deg: 38.819481216253259, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.69535065062902235, intercept_m: 0.0088827485012412163, angle_deg: 34.812845460139648, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.75447328727840868, intercept_m: 0.008909926975052343, angle_deg: 37.033578056881645, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.67187189040140138, intercept_m: 0.0085350965321684298, angle_deg: 33.896043809356634, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 6, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.68375554962416607, intercept_m: 0.0086448557771398246, angle_deg: 34.362585041435537, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.65676340448483606, intercept_m: 0.0084353290934147535, angle_deg: 33.295444161404333, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.65636455758077739, intercept_m: 0.0084134447845300841, angle_deg: 33.279475589401891, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.66786895605995966, intercept_m: 0.0086607153441071848, angle_deg: 33.73773144858847, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.70498184788559193, intercept_m: 0.0089078743015963292, angle_deg: 35.183141877714533, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.70355766504492745, intercept_m: 0.008991789498031106, angle_deg: 35.128596494545469, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 9, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.71793871166384104, intercept_m: 0.0090900250017044645, angle_deg: 35.676029904878206, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 7, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.62638717880036032, intercept_m: 0.0077275725929550733, angle_deg: 32.06250136982522, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 8, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.59893847358595464, intercept_m: 0.0078389215965465938, angle_deg: 30.919014276150449, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.86991609065320041, intercept_m: 0.010002923840923461, angle_deg: 41.020532471219219, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 21, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.58773574125482564, intercept_m: 0.0080278254039135646, angle_deg: 30.444275916642283, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.70978853598113312, intercept_m: 0.0085897952926489232, angle_deg: 35.366695727087915, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.57803226587699386, intercept_m: 0.0080630814011628318, angle_deg: 30.029297994231491, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.71214776429578885, intercept_m: 0.0086610745919547642, angle_deg: 35.456483850987752, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.6062201049152901, intercept_m: 0.0082000731246447776, angle_deg: 31.225085936966014, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.70543377235986005, intercept_m: 0.0086835742046092457, angle_deg: 35.200435040671159, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.72797770068018708, intercept_m: 0.0088789881197549221, angle_deg: 36.05378307899089, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.73348821178294099, intercept_m: 0.0088088539368145844, angle_deg: 36.259607898932089, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.58453300859480506, intercept_m: 0.0077714591161010451, angle_deg: 30.307695522750191, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 49, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.79671113023986417, intercept_m: 0.009189962921673964, angle_deg: 38.544722336238692, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 22, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.63205133494126775, intercept_m: 0.0082046626848163873, angle_deg: 32.294988225741911, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.72394980461507219, intercept_m: 0.0087566044573631902, angle_deg: 35.902651454478537, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.75633305493809211, intercept_m: 0.009262570195007775, angle_deg: 37.10142126539975, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 21, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.55015135046830488, intercept_m: 0.0078010247404027991, angle_deg: 28.817451085657595, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.0346313695213616, intercept_m: 0.011472029622811663, angle_deg: 45.975134737528727, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.5631402503103351, intercept_m: 0.0079356945273567313, angle_deg: 29.385612423439778, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.97372497264722713, intercept_m: 0.011164112223983143, angle_deg: 44.237300397822167, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.90965996170268937, intercept_m: 0.010652106592693404, angle_deg: 42.291535180967664, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
  profile:
    - [0.00050000000000000001, 0.0071753854640904686]
    - [0.0015, 0.0072517729831491108]
    - [0.0025000000000000001, 0.006974427854403613]
    - [0.0035000000000000001, 0.0066472609528795898]
    - [0.0045000000000000005, 0.0057975209713855393]
    - [0.0054999999999999997, 0.005079528179913962]
    - [0.0065000000000000006, 0.0045130552398849168]
    - [0.0074999999999999997, 0.0034321601307318126]
    - [0.0085000000000000006, 0.0026709546662436866]
    - [0.0094999999999999998, 0.0018972635725989788]
    - [0.010500000000000001, 0.0011819363014029423]
    - [0.0115, 0.00084525070772476082]
    - [0.012500000000000001, 0.00073776404455102587]
    - [0.0135, 0.00071446858826008897]
