ok: true
error: ""
angle_deg: 44.260211659258935
angle_std_deg: 6.8765113707697614
particles: 1000
simulated_time: 0.5231727798525353
wall_time: 94.914962095000007
steps: 76504
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 44.260211659258935
  angle_of_repose_std_deg: 6.8765113707697614
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.46526434238779724
  funnel_outlet_height_m: 0.017237096074254651
  kinetic_energy_per_particle_j: 5.3533715879028599e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011409494539861422
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.013057438690750406
  profile_angle_deg: 42.483682644939741
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.5231727798525353
  steps: 76504
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 94.914962095000007
measurement:
  mean_deg: 44.260211659258935
  std_deg: 6.8765113707697614
  profile_angle_deg: 42.483682644939741
  d50_m: 0.0015
  apex_z_m: 0.011409494539861422
  pile_height_m: 0.011409494539861422
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0084094945398614229
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 2
  representative_azimuth_rad: 0.17453292519943295
  side_angles_deg: [43.014478187235326, 47.713449507645976, 40.142934833360158, 42.772262804724754, 42.810346467747777, 45.639187084411333, 33.38754267551883, 44.277552268134727, 34.60518824392031, 42.179131889795208, 33.761488130079002, 39.645054145008828, 40.988900374542098, 42.015232470747343, 40.24624194658265, 39.657426205773454, 42.148307383994357, 41.345626606292157, 42.148307383994357, 45.68919559100226, 51.597873657295942, 48.574812670966956, 52.140277065419234, 49.512889157579821, 52.98687212694189, 43.773471991259889, 46.741862130164826, 41.105105287231865, 43.305033650481498, 38.871483415066976, 40.233924568141965, 38.146415707181909, 41.995215095665927, 37.812007670883105, 41.600803351041868, 38.412159442501292, 36.503557803419966, 40.647749104652753, 41.243958539245867, 37.343998892907614, 44.43405597707487, 38.394123317121959, 45.662211898245864, 36.631160850044395, 48.583144670869622, 40.75921592005794, 46.944589532461201, 37.95179688211212, 45.357128721872265, 39.926070939846092, 53.516405053137873, 40.295983274897353, 52.314009888531814, 42.372633012893616, 53.947058148352355, 35.175631169801946, 55.573922608175998, 42.089826720550107, 66.829723463056425, 38.329620041708345, 67.073735842036868, 47.14045342207757, 58.179669718639396, 44.864200048573046, 59.267311354724256, 40.842378811700335, 55.13844696423206, 41.34197489774057, 47.895944804666556, 40.843061062823892, 48.381065690503782, 43.941359229550599]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.93298762658350853, intercept_m: 0.013459726865527422, angle_deg: 43.014478187235326, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 15, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.099504032084369, intercept_m: 0.015587784217910967, angle_deg: 47.713449507645976, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.8433597182247583, intercept_m: 0.01308538223024314, angle_deg: 40.142934833360158, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.92511133286084846, intercept_m: 0.013893674306409406, angle_deg: 42.772262804724754, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.92634563561600292, intercept_m: 0.013911294835488593, angle_deg: 42.810346467747777, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.0225645021731338, intercept_m: 0.014745927016189478, angle_deg: 45.639187084411333, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 50, converged: false}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.65906660284932117, intercept_m: 0.011890208079186677, angle_deg: 33.38754267551883, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 8, iterations: 20, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.97509453222115494, intercept_m: 0.014477973810364255, angle_deg: 44.277552268134727, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 22, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.68998744565991177, intercept_m: 0.012162267468215504, angle_deg: 34.60518824392031, r_min_m: 0.0056249999999999998, r_max_m: 0.015375, n_points: 11, n_inliers: 8, iterations: 17, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.90608117727774184, intercept_m: 0.014393387842535589, angle_deg: 42.179131889795208, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.66846870079102105, intercept_m: 0.011669165196486329, angle_deg: 33.761488130079002, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.82859730824549638, intercept_m: 0.013852048373211072, angle_deg: 39.645054145008828, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 8, iterations: 21, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.86894667993750896, intercept_m: 0.013419186539493339, angle_deg: 40.988900374542098, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.90088555371746881, intercept_m: 0.014309260139762078, angle_deg: 42.015232470747343, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.84644989874119048, intercept_m: 0.013378018200234237, angle_deg: 40.24624194658265, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.8289615606291032, intercept_m: 0.013443576075377679, angle_deg: 39.657426205773454, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 11, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.90510198541283537, intercept_m: 0.013839463710221971, angle_deg: 42.148307383994357, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.87993339959051187, intercept_m: 0.013753147856015236, angle_deg: 41.345626606292157, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.90510198541283537, intercept_m: 0.013839463710221971, angle_deg: 42.148307383994357, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.0243515573600526, intercept_m: 0.015115353883946707, angle_deg: 45.68919559100226, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.2615898149532345, intercept_m: 0.017247143879284124, angle_deg: 51.597873657295942, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.1332726631807135, intercept_m: 0.015305730807603026, angle_deg: 48.574812670966956, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.2864211699956951, intercept_m: 0.017488415839717417, angle_deg: 52.140277065419234, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.1713830575839561, intercept_m: 0.016076719299319524, angle_deg: 49.512889157579821, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.3264123898727007, intercept_m: 0.018037299904429094, angle_deg: 52.98687212694189, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.95807713255540594, intercept_m: 0.014255628908777003, angle_deg: 43.773471991259889, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.0627288183388555, intercept_m: 0.015671564620225766, angle_deg: 46.741862130164826, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.87251252560017267, intercept_m: 0.013620855738054809, angle_deg: 41.105105287231865, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.94251821279078607, intercept_m: 0.014410795093363429, angle_deg: 43.305033650481498, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.80607685078600133, intercept_m: 0.013126534611766083, angle_deg: 38.871483415066976, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 14, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.84608095959710095, intercept_m: 0.013327708109016073, angle_deg: 40.233924568141965, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.78540916110434911, intercept_m: 0.012765960863136708, angle_deg: 38.146415707181909, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.90025283759059982, intercept_m: 0.014194444414930662, angle_deg: 41.995215095665927, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.77601523486990509, intercept_m: 0.012920204897217282, angle_deg: 37.812007670883105, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.88786661960855606, intercept_m: 0.014118678141049775, angle_deg: 41.600803351041868, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.79293583177203797, intercept_m: 0.013034807113616056, angle_deg: 38.412159442501292, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.74005717468305321, intercept_m: 0.012519548760576938, angle_deg: 36.503557803419966, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.85855029634097368, intercept_m: 0.013519770682422799, angle_deg: 40.647749104652753, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 11, iterations: 14, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.87678994164842328, intercept_m: 0.014044299557401198, angle_deg: 41.243958539245867, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 18, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.76301014336175488, intercept_m: 0.012860742513568751, angle_deg: 37.343998892907614, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.98043742167414571, intercept_m: 0.015243452146523869, angle_deg: 44.43405597707487, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.79242324672998166, intercept_m: 0.013102885459052782, angle_deg: 38.394123317121959, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.0233868978809424, intercept_m: 0.015005047180881824, angle_deg: 45.662211898245864, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.74350970882683209, intercept_m: 0.012859709469093247, angle_deg: 36.631160850044395, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.1336049037499938, intercept_m: 0.016433229944663522, angle_deg: 48.583144670869622, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.86193543515220494, intercept_m: 0.013594343382512683, angle_deg: 40.75921592005794, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.0702916335304622, intercept_m: 0.015815949451160573, angle_deg: 46.944589532461201, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.77993167551441678, intercept_m: 0.01318823955210862, angle_deg: 37.95179688211212, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.0125444973124262, intercept_m: 0.015376105373876674, angle_deg: 45.357128721872265, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.83690321362154918, intercept_m: 0.013475815374012497, angle_deg: 39.926070939846092, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 12, iterations: 22, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.3522319958280939, intercept_m: 0.018234801403859524, angle_deg: 53.516405053137873, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.84794115476033705, intercept_m: 0.013248567849648714, angle_deg: 40.295983274897353, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 25, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.2945028704114596, intercept_m: 0.017557316415921155, angle_deg: 52.314009888531814, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 33, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.91224995934604924, intercept_m: 0.014112477173833073, angle_deg: 42.372633012893616, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 14, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.3737108381885181, intercept_m: 0.018485735236260372, angle_deg: 53.947058148352355, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 34, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.70478562948201562, intercept_m: 0.011830647225050643, angle_deg: 35.175631169801946, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 10, iterations: 13, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.4590381920596684, intercept_m: 0.019573355866709354, angle_deg: 55.573922608175998, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.90324686747538685, intercept_m: 0.014296851375727079, angle_deg: 42.089826720550107, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -2.3365216747275213, intercept_m: 0.028358931099971285, angle_deg: 66.829723463056425, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.79059215960271023, intercept_m: 0.012923409588566319, angle_deg: 38.329620041708345, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 23, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -2.3643074694289545, intercept_m: 0.028578306047972016, angle_deg: 67.073735842036868, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.0776530052250612, intercept_m: 0.016532854618408518, angle_deg: 47.14045342207757, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.6115577938394208, intercept_m: 0.020816609725440898, angle_deg: 58.179669718639396, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.99527088732769631, intercept_m: 0.015302411585774037, angle_deg: 44.864200048573046, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.6820052305623359, intercept_m: 0.021240705468750995, angle_deg: 59.267311354724256, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 7, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.86446841389009277, intercept_m: 0.01357349879625591, angle_deg: 40.842378811700335, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.4355182250977561, intercept_m: 0.018434603108928284, angle_deg: 55.13844696423206, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.87982032319380765, intercept_m: 0.013615078438975876, angle_deg: 41.34197489774057, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.1065644753698236, intercept_m: 0.015547500261861618, angle_deg: 47.895944804666556, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.86448922019583774, intercept_m: 0.01303262593433762, angle_deg: 40.843061062823892, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.1255776866504477, intercept_m: 0.015709292995822514, angle_deg: 48.381065690503782, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 22, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.96371280647415403, intercept_m: 0.013816908295934486, angle_deg: 43.941359229550599, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
  profile:
    - [0.00037500000000000001, 0.010268968696899985]
    - [0.0011250000000000001, 0.010576771676855404]
    - [0.0018749999999999999, 0.010451103861105584]
    - [0.0026250000000000002, 0.010398776380524772]
    - [0.003375, 0.010424931782862121]
    - [0.0041250000000000002, 0.010236581855340845]
    - [0.004875, 0.0098439842760021153]
    - [0.0056249999999999998, 0.0092612868447440391]
    - [0.0063750000000000005, 0.0082178650751756968]
    - [0.0071250000000000003, 0.0075907819500640218]
    - [0.0078750000000000001, 0.0070296864368066718]
    - [0.0086250000000000007, 0.0059393251739676967]
    - [0.0093749999999999997, 0.0055578990366727653]
    - [0.010125, 0.0046055757230584159]
    - [0.010875000000000001, 0.0041938382276653485]
    - [0.011625, 0.0032284084273151458]
    - [0.012375000000000001, 0.0028832876665824021]
    - [0.013125, 0.0020771710052744047]
    - [0.013875, 0.0014999097258930284]
