ok: true
error: ""
angle_deg: 40.765168045409432
angle_std_deg: 1.8880373580862255
particles: 5018
simulated_time: 0.46000223794259448
wall_time: 266.07502627899999
steps: 309350
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 40.765168045409432
  angle_of_repose_std_deg: 1.8880373580862255
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.30800149844728625
  funnel_outlet_height_m: 0.011244553276984188
  kinetic_energy_per_particle_j: 8.0363301606691339e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0078646794087117063
  pile_radius_m: 0.011297186263453524
  profile_angle_deg: .nan
  settle_end_time_s: 0.098000476778721896
  sides_fitted: 26
  simulated_time_s: 0.46000223794259448
  steps: 309350
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 266.07502627899999
measurement:
  mean_deg: 40.765168045409432
  std_deg: 1.8880373580862255
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0078646794087117063
  pile_height_m: 0.0078646794087117063
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0058646794087117062
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 26
  n_sides_skipped: 46
  representative_section: 19
  representative_azimuth_rad: 1.6580627893946129
  side_angles_deg: [38.919900646864669, 38.19946481700142, 41.872659266659682, 41.040762615143315, 42.65066407262578, 40.064791377608685, 37.103917702353293, 37.327647982507187, 41.985717499900147, 37.975651999885763, 42.907702059657232, 39.765222895435635, 42.690796076748917, 41.224194134301243, 44.914048508798246, 39.102910093675895, 40.745914002252938, 41.373121645844833, 40.109401661206206, 43.172537196734481, 42.251733929158213, 41.498024003208791, 40.637602278805076, 40.330780228994421, 40.758144592605234, 41.271057892668061]
  warnings:
    - "46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.80747191466760759, intercept_m: 0.0094428021777782506, angle_deg: 38.919900646864669, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.78690727892319867, intercept_m: 0.0092667351161374815, angle_deg: 38.19946481700142, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.89638770599930295, intercept_m: 0.01039559932791073, angle_deg: 41.872659266659682, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.87053656056376338, intercept_m: 0.010169785004072906, angle_deg: 41.040762615143315, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.9211804179473102, intercept_m: 0.010454655957340081, angle_deg: 42.65066407262578, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.84102848412845088, intercept_m: 0.0099253254741083711, angle_deg: 40.064791377608685, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 21, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.75640155260656605, intercept_m: 0.0090549104094700423, angle_deg: 37.103917702353293, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.76255872223295007, intercept_m: 0.0091154596415328523, angle_deg: 37.327647982507187, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.89995277350113012, intercept_m: 0.0099889898231012384, angle_deg: 41.985717499900147, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.78060150658933292, intercept_m: 0.0092745335870999049, angle_deg: 37.975651999885763, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.92950788192661227, intercept_m: 0.010086969745057364, angle_deg: 42.907702059657232, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.83214079014142983, intercept_m: 0.0094769601528784057, angle_deg: 39.765222895435635, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 21, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.92247606074951871, intercept_m: 0.010033577462767847, angle_deg: 42.690796076748917, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.87617998516664175, intercept_m: 0.0095938663708000568, angle_deg: 41.224194134301243, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 8, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.99700421879660006, intercept_m: 0.010639768738092664, angle_deg: 44.914048508798246, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.81276229414808354, intercept_m: 0.0095285883704399783, angle_deg: 39.102910093675895, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.8615308729036778, intercept_m: 0.010010753595440821, angle_deg: 40.745914002252938, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.88078520033197638, intercept_m: 0.010138992788600927, angle_deg: 41.373121645844833, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.84235867545801169, intercept_m: 0.0097926689175015149, angle_deg: 40.109401661206206, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.93816091567413762, intercept_m: 0.010063081871441736, angle_deg: 43.172537196734481, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 26, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.90839127978301737, intercept_m: 0.010532841974328825, angle_deg: 42.251733929158213, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 21, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.88466378396023349, intercept_m: 0.010432128290258235, angle_deg: 41.498024003208791, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 19, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.858242708952762, intercept_m: 0.010396473960998937, angle_deg: 40.637602278805076, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.84898568086191606, intercept_m: 0.010344783412675331, angle_deg: 40.330780228994421, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.86190284598828293, intercept_m: 0.010455660587113984, angle_deg: 40.758144592605234, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.87762686468725881, intercept_m: 0.010544068550211009, angle_deg: 41.271057892668061, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
  profile:
    - [0.00050000000000000001, 0.00758688180062023]
    - [0.0015, 0.0072656696768079133]
    - [0.0025000000000000001, 0.0071161570375335541]
    - [0.0035000000000000001, 0.0066784632198833311]
    - [0.0045000000000000005, 0.0061771326177862598]
    - [0.0054999999999999997, 0.0055100739358125185]
    - [0.0065000000000000006, 0.0044406384037934199]
    - [0.0074999999999999997, 0.0032295539317841941]
    - [0.0085000000000000006, 0.0024337129027921529]
    - [0.0094999999999999998, 0.0017150654554637765]
    - [0.010500000000000001, 0.0011733018205947079]
    - [0.0115, 0.00095058939531093931]
    - [0.012500000000000001, 0.0007828275360589296]
