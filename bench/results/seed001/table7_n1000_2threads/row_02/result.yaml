ok: true
error: ""
angle_deg: 21.849194831248692
angle_std_deg: 4.8791209120061874
particles: 986
simulated_time: 0.44529591567588345
wall_time: 697.69233805299996
steps: 65116
warnings:
  - "measurement: pile height 0.007815 m = 5.21 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 1.74 d50 + bottom 1.74 d50"
  - "measurement: 14 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 1 fitted sides have a surface that rises away from the axis: check the axis"
metrics:
  angle_of_repose_deg: 21.849194831248692
  angle_of_repose_std_deg: 4.8791209120061874
  crop_bottom_m: 0.0026049012816091095
  crop_reduced: 1
  crop_top_m: 0.0026049012816091095
  discharge_end_time_s: 0.36741905149941967
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 6.8115373008111048e-10
  particles_in_funnel: 0
  particles_in_pile: 986
  particles_lost: 14
  pile_height_m: 0.0078147038448273271
  pile_mass_kg: 0.0050529768939419255
  pile_radius_m: 0.025022889841899796
  profile_angle_deg: 23.443305356397758
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 58
  simulated_time_s: 0.44529591567588345
  steps: 65116
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 697.69233805299996
measurement:
  mean_deg: 21.849194831248692
  std_deg: 4.8791209120061874
  profile_angle_deg: 23.443305356397758
  d50_m: 0.0015
  apex_z_m: 0.0078147038448273271
  pile_height_m: 0.0078147038448273271
  crop_top_m: 0.0026049012816091095
  crop_bottom_m: 0.0026049012816091095
  fit_z_min_m: 0.0026049012816091095
  fit_z_max_m: 0.0052098025632182181
  crop_reduced: true
  n_particles: 986
  n_particles_above_plate: 986
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 58
  n_sides_skipped: 14
  representative_section: 13
  representative_azimuth_rad: 1.1344640137963142
  side_angles_deg: [21.004894324967438, 20.106318640524194, 26.260399622707123, 22.139079591897996, 26.260399622707123, 21.70063539001756, 14.630636583141809, 22.335360589136947, 24.350627299427448, 28.386515952520494, 1.3803825079965522, 22.945182872551737, 22.086570457957308, 23.163921163396065, 14.358932479056744, 15.669046097804479, 17.863904899503993, 25.241270385542151, 23.393775177735098, 22.350554354596593, 17.865994685839137, 22.079772565491879, 18.020491725037548, 25.91031646975113, 19.14496766291807, 25.122346949503182, 17.068750414441645, 20.359466535150144, 12.366651727717471, 22.539115450080569, 16.240675761850543, 20.700400811730365, 30.073775218857527, 19.409313821677046, 22.462693391966042, 19.409313821677046, 25.80237182448343, 19.409313821677046, 23.89740195789954, 25.754744924808023, 28.974713544082881, 23.577827160533609, 22.537170748551667, 21.150398462917352, 12.048931053288765, 22.594342739345407, 28.763128825906161, 22.675305204605639, 28.437839037669299, 23.474153291614019, 23.559429541892072, 27.41619734703432, 21.209645480776199, 23.734804091651075, 22.289797034210867, 27.367192429341532, 26.06748816101458, 22.108648502242723]
  warnings:
    - pile height 0.007815 m = 5.21 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 1.74 d50 + bottom 1.74 d50
    - "14 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - "1 fitted sides have a surface that rises away from the axis: check the axis"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.38396204741559836, intercept_m: 0.0082400535099442646, angle_deg: 21.004894324967438, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.36607308799140348, intercept_m: 0.0079448018228903267, angle_deg: 20.106318640524194, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.49337109517536726, intercept_m: 0.010291808138490312, angle_deg: 26.260399622707123, r_min_m: 0.00975, r_max_m: 0.01575, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.4068526415793296, intercept_m: 0.0083641766751945679, angle_deg: 22.139079591897996, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.49337109517536726, intercept_m: 0.010291808138490312, angle_deg: 26.260399622707123, r_min_m: 0.00975, r_max_m: 0.01575, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.39796117813518872, intercept_m: 0.0082939813929852405, angle_deg: 21.70063539001756, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.26105155822550208, intercept_m: 0.006945754155641826, angle_deg: 14.630636583141809, r_min_m: 0.0067499999999999999, r_max_m: 0.01575, n_points: 7, n_inliers: 6, iterations: 22, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.41085104091404601, intercept_m: 0.0088298263110471661, angle_deg: 22.335360589136947, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.45258149132805492, intercept_m: 0.0094114120067009741, angle_deg: 24.350627299427448, r_min_m: 0.0082500000000000004, r_max_m: 0.017250000000000001, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.5403938776722943, intercept_m: 0.010088287534649458, angle_deg: 28.386515952520494, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: 0.024096882106886028, intercept_m: 0.0048971953741739566, angle_deg: 1.3803825079965522, r_min_m: 0.00075000000000000002, r_max_m: 0.012750000000000001, n_points: 6, n_inliers: 5, iterations: 14, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.42334615065266751, intercept_m: 0.0085911591769711471, angle_deg: 22.945182872551737, r_min_m: 0.0067499999999999999, r_max_m: 0.012750000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.40578488181177497, intercept_m: 0.0089641840386717637, angle_deg: 22.086570457957308, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 5, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.42785538009120799, intercept_m: 0.0083211050501458377, angle_deg: 23.163921163396065, r_min_m: 0.0067499999999999999, r_max_m: 0.014250000000000001, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.25599248556821441, intercept_m: 0.0074477258746464981, angle_deg: 14.358932479056744, r_min_m: 0.0067499999999999999, r_max_m: 0.02325, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.28050447904421605, intercept_m: 0.0072968900051555022, angle_deg: 15.669046097804479, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 17, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.32229564100727603, intercept_m: 0.0078299708831683495, angle_deg: 17.863904899503993, r_min_m: 0.0067499999999999999, r_max_m: 0.014250000000000001, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.47144438125947841, intercept_m: 0.0098290765259582726, angle_deg: 25.241270385542151, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.43260965976144611, intercept_m: 0.0090926492973891684, angle_deg: 23.393775177735098, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.4111610181413759, intercept_m: 0.0089058428073369063, angle_deg: 22.350554354596593, r_min_m: 0.0067499999999999999, r_max_m: 0.017250000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.32233590381447152, intercept_m: 0.0075930738933731911, angle_deg: 17.865994685839137, r_min_m: 0.0067499999999999999, r_max_m: 0.018749999999999999, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.40564670650978352, intercept_m: 0.0088176324681023006, angle_deg: 22.079772565491879, r_min_m: 0.0067499999999999999, r_max_m: 0.017250000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.3253151481868552, intercept_m: 0.007643872953521689, angle_deg: 18.020491725037548, r_min_m: 0.0067499999999999999, r_max_m: 0.018749999999999999, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.48579644028720337, intercept_m: 0.010437243055925935, angle_deg: 25.91031646975113, r_min_m: 0.00975, r_max_m: 0.01575, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.34716023008801156, intercept_m: 0.008232401665273165, angle_deg: 19.14496766291807, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.4689099284711884, intercept_m: 0.0094429188570101207, angle_deg: 25.122346949503182, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.30704324282346757, intercept_m: 0.0078786951918522422, angle_deg: 17.068750414441645, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.3710915912774026, intercept_m: 0.0083114876781795292, angle_deg: 20.359466535150144, r_min_m: 0.0067499999999999999, r_max_m: 0.01575, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.21925416442205911, intercept_m: 0.0065519374544324698, angle_deg: 12.366651727717471, r_min_m: 0.0067499999999999999, r_max_m: 0.01575, n_points: 7, n_inliers: 7, iterations: 17, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.41501361379715984, intercept_m: 0.0090501218866681742, angle_deg: 22.539115450080569, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.29129686355532569, intercept_m: 0.007348008218364962, angle_deg: 16.240675761850543, r_min_m: 0.0067499999999999999, r_max_m: 0.017250000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.37787650612885226, intercept_m: 0.0084141634572623726, angle_deg: 20.700400811730365, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.57906837469316175, intercept_m: 0.010627379263706285, angle_deg: 30.073775218857527, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 21, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.35233831685943018, intercept_m: 0.0081049004225416457, angle_deg: 19.409313821677046, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.41345092973769698, intercept_m: 0.0089995193886513516, angle_deg: 22.462693391966042, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.35233831685943018, intercept_m: 0.0081049004225416457, angle_deg: 19.409313821677046, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.48346995925393599, intercept_m: 0.0094457247497218445, angle_deg: 25.80237182448343, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.35233831685943018, intercept_m: 0.0081049004225416457, angle_deg: 19.409313821677046, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.44308475594680291, intercept_m: 0.0089810944876757247, angle_deg: 23.89740195789954, r_min_m: 0.0067499999999999999, r_max_m: 0.014250000000000001, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.4824448266381095, intercept_m: 0.009447818027401229, angle_deg: 25.754744924808023, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.55373225761486866, intercept_m: 0.010390840552117793, angle_deg: 28.974713544082881, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.43642848090814867, intercept_m: 0.008866903921027269, angle_deg: 23.577827160533609, r_min_m: 0.0052500000000000003, r_max_m: 0.01575, n_points: 8, n_inliers: 6, iterations: 28, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.41497382696410995, intercept_m: 0.0087632220220470371, angle_deg: 22.537170748551667, r_min_m: 0.0052500000000000003, r_max_m: 0.014250000000000001, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.38687881842855937, intercept_m: 0.0085865917149507906, angle_deg: 21.150398462917352, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 4, iterations: 16, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.21344931626081176, intercept_m: 0.0071433720436988356, angle_deg: 12.048931053288765, r_min_m: 0.0022500000000000003, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.41614398259491037, intercept_m: 0.0085020911947474576, angle_deg: 22.594342739345407, r_min_m: 0.0037499999999999999, r_max_m: 0.01575, n_points: 9, n_inliers: 8, iterations: 24, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.54891693287088683, intercept_m: 0.010941660910772283, angle_deg: 28.763128825906161, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 4, iterations: 25, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.41780272878384045, intercept_m: 0.0085305980996650977, angle_deg: 22.675305204605639, r_min_m: 0.0037499999999999999, r_max_m: 0.01575, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.54155177916688235, intercept_m: 0.010846583628599511, angle_deg: 28.437839037669299, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 4, iterations: 26, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.43427608225541675, intercept_m: 0.0086083291004681282, angle_deg: 23.474153291614019, r_min_m: 0.0052500000000000003, r_max_m: 0.01575, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.43604627576401178, intercept_m: 0.0086185768003878421, angle_deg: 23.559429541892072, r_min_m: 0.0052500000000000003, r_max_m: 0.01575, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.51870947258394728, intercept_m: 0.010168541691621586, angle_deg: 27.41619734703432, r_min_m: 0.0067499999999999999, r_max_m: 0.014250000000000001, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.38806812266185492, intercept_m: 0.0082717976153036804, angle_deg: 21.209645480776199, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.4396940004043714, intercept_m: 0.0092203266435421285, angle_deg: 23.734804091651075, r_min_m: 0.0052500000000000003, r_max_m: 0.017250000000000001, n_points: 8, n_inliers: 8, iterations: 23, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.40992187586807877, intercept_m: 0.0084293828845454742, angle_deg: 22.289797034210867, r_min_m: 0.0052500000000000003, r_max_m: 0.014250000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.51762453064964109, intercept_m: 0.010158130899913406, angle_deg: 27.367192429341532, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.48919151825032137, intercept_m: 0.0095592100556026478, angle_deg: 26.06748816101458, r_min_m: 0.0082500000000000004, r_max_m: 0.01575, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.4062337363009097, intercept_m: 0.0084527245103177585, angle_deg: 22.108648502242723, r_min_m: 0.0082500000000000004, r_max_m: 0.014250000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
  profile:
    - [0.00075000000000000002, 0.0052857366901448684]
    - [0.0022500000000000003, 0.0051524160136965751]
    - [0.0037499999999999999, 0.0051695878127206865]
    - [0.0052500000000000003, 0.0055874303947428582]
    - [0.0067499999999999999, 0.0055220943505277491]
    - [0.0082500000000000004, 0.005341179739479794]
    - [0.00975, 0.0053173970015630611]
    - [0.01125, 0.0042349316478397757]
    - [0.012750000000000001, 0.003530349496521804]
    - [0.014250000000000001, 0.0027906631281928102]
    - [0.01575, 0.0017805606169717604]
    - [0.017250000000000001, 0.0014999188058265039]
    - [0.020250000000000001, 0.0014999191667745642]
