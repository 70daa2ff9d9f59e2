ok: true
error: ""
angle_deg: 48.600913169871816
angle_std_deg: 6.5411486131275645
particles: 1000
simulated_time: 0.45528012903184034
wall_time: 51.724261151
steps: 66576
warnings:
  - "measurement: 3 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 48.600913169871816
  angle_of_repose_std_deg: 6.5411486131275645
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.41334643293682138
  funnel_outlet_height_m: 0.016853976352775524
  kinetic_energy_per_particle_j: 8.1358250356887568e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011434957714221337
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011916561280396257
  profile_angle_deg: 47.711383122955802
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.45528012903184034
  steps: 66576
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 51.724261151
measurement:
  mean_deg: 48.600913169871816
  std_deg: 6.5411486131275645
  profile_angle_deg: 47.711383122955802
  d50_m: 0.0015
  apex_z_m: 0.011434957714221337
  pile_height_m: 0.011434957714221337
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0084349577142213382
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 26
  representative_azimuth_rad: 2.2689280275926285
  side_angles_deg: [47.952212244900991, 50.433648485231103, 54.491189185210217, 55.479231866634073, 49.471152013195038, 55.548403041774456, 47.482036468657022, 46.823836969408354, 54.047964831635177, 45.942657404588907, 52.603565335261301, 41.835291291941417, 49.538603903793827, 38.143215125907091, 49.561720166585708, 37.759819305267179, 50.064746269525216, 35.406405680847911, 52.46777918023264, 32.373363348326478, 54.564436198394397, 38.607623241084177, 58.327404244356075, 46.004835668731019, 58.327404244356075, 55.586912965221693, 49.235296497436799, 61.192130819710655, 48.902904984824048, 58.672052295260023, 45.615412007747231, 49.109527105956033, 55.844668305799424, 46.875007213264148, 56.329788501614118, 47.325277843316691, 61.753115974439545, 42.952153925739012, 51.158390195074929, 43.544816658843885, 54.745805965573176, 40.913946130593331, 56.665832833463099, 49.337364463400284, 57.297548309556348, 46.393664023329066, 58.446870934871612, 44.753205970941181, 55.195882997659858, 47.661031102888721, 54.962585028170608, 47.661031102888721, 50.232275657013254, 46.90355946775815, 40.702407877359839, 47.730154018995911, 38.757062130522243, 45.037884403505117, 41.859334241949753, 38.197086429414298, 42.015689342537705, 42.47354570778473, 43.149813897766592, 42.779835751770349, 41.033150269130893, 43.485688174619575, 48.321020171292226, 52.647808465066078, 46.443261685477125, 55.515309244914882, 45.921154991293932, 54.668936429168838]
  warnings:
    - 3 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.1087514127173943, intercept_m: 0.016193808926443259, angle_deg: 47.952212244900991, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.2102387708163205, intercept_m: 0.016735956852471711, angle_deg: 50.433648485231103, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 21, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.401492371214287, intercept_m: 0.019147960144589894, angle_deg: 54.491189185210217, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.4538797794242793, intercept_m: 0.018723027881436805, angle_deg: 55.479231866634073, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.1696565449822458, intercept_m: 0.016512574532328222, angle_deg: 49.471152013195038, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.4576455314103702, intercept_m: 0.018746830220666134, angle_deg: 55.548403041774456, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.0906218219564821, intercept_m: 0.015979408292104608, angle_deg: 47.482036468657022, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.0657800473477821, intercept_m: 0.015192103999778028, angle_deg: 46.823836969408354, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.3788077692169651, intercept_m: 0.019012404458780767, angle_deg: 54.047964831635177, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.0334584440273773, intercept_m: 0.01494088994162739, angle_deg: 45.942657404588907, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.3081143978114709, intercept_m: 0.018369774688816901, angle_deg: 52.603565335261301, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.89521215373281404, intercept_m: 0.013792798765189913, angle_deg: 41.835291291941417, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.1724482498839968, intercept_m: 0.017283400070561224, angle_deg: 49.538603903793827, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 25, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.7853188457438951, intercept_m: 0.012908971261528812, angle_deg: 38.143215125907091, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.1734067614179051, intercept_m: 0.017292981425957341, angle_deg: 49.561720166585708, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.7745568876214457, intercept_m: 0.012780499249154751, angle_deg: 37.759819305267179, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.1944922807209735, intercept_m: 0.017535313376233621, angle_deg: 50.064746269525216, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 4, iterations: 8, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.71083128677129714, intercept_m: 0.012305089095373513, angle_deg: 35.406405680847911, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.3017090154458526, intercept_m: 0.018171502003358157, angle_deg: 52.46777918023264, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.633967359070709, intercept_m: 0.011494305922522296, angle_deg: 32.373363348326478, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 22, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.405288588256951, intercept_m: 0.019455111779382781, angle_deg: 54.564436198394397, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 50, converged: false}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.79850737468679878, intercept_m: 0.0129152577357107, angle_deg: 38.607623241084177, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.6208715203210093, intercept_m: 0.021789599412940893, angle_deg: 58.327404244356075, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 33, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.0357052297037079, intercept_m: 0.014951586328946805, angle_deg: 46.004835668731019, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.6208715203210093, intercept_m: 0.021789599412940893, angle_deg: 58.327404244356075, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 33, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.4597478007176197, intercept_m: 0.019790401906486052, angle_deg: 55.586912965221693, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.1599550382414856, intercept_m: 0.01667780609413707, angle_deg: 49.235296497436799, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 22, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.8184016198388686, intercept_m: 0.022926324860525968, angle_deg: 61.192130819710655, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.1464388549219042, intercept_m: 0.016222946722766834, angle_deg: 48.902904984824048, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.6429052511451283, intercept_m: 0.021371802525060813, angle_deg: 58.672052295260023, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 19, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.0217160177064137, intercept_m: 0.015319923993157266, angle_deg: 45.615412007747231, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.1548195319605397, intercept_m: 0.017080276750848868, angle_deg: 49.109527105956033, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 44, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.4739257537278356, intercept_m: 0.0197754313638243, angle_deg: 55.844668305799424, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 4, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.0676894030332968, intercept_m: 0.016378657313833558, angle_deg: 46.875007213264148, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.5011268832704887, intercept_m: 0.019970389638977275, angle_deg: 56.329788501614118, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 4, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.0846493770797554, intercept_m: 0.016047473495584094, angle_deg: 47.325277843316691, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.8613332807323777, intercept_m: 0.022893965562863171, angle_deg: 61.753115974439545, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 10, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.93095506389697291, intercept_m: 0.014350719547733225, angle_deg: 42.952153925739012, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 47, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.241901191234889, intercept_m: 0.017896045789165115, angle_deg: 51.158390195074929, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 21, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.9504522654899229, intercept_m: 0.014427515936453724, angle_deg: 43.544816658843885, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.4147475396553828, intercept_m: 0.019824174696085408, angle_deg: 54.745805965573176, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.86665330814171548, intercept_m: 0.013411201508980168, angle_deg: 40.913946130593331, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.5203779400347017, intercept_m: 0.020835682967440719, angle_deg: 56.665832833463099, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 26, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.1641420122872814, intercept_m: 0.016638959454026055, angle_deg: 49.337364463400284, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.557513480035031, intercept_m: 0.021348923195056185, angle_deg: 57.297548309556348, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 24, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.0498709499312109, intercept_m: 0.015767627304243199, angle_deg: 46.393664023329066, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.6284602576261555, intercept_m: 0.02225558308828075, angle_deg: 58.446870934871612, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.99142215811274048, intercept_m: 0.01535028332141259, angle_deg: 44.753205970941181, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.4385908526072222, intercept_m: 0.020482583153917166, angle_deg: 55.195882997659858, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.097485189319404, intercept_m: 0.016234328702451565, angle_deg: 47.661031102888721, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.4261649487523906, intercept_m: 0.020343337173358764, angle_deg: 54.962585028170608, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.097485189319404, intercept_m: 0.016234328702451565, angle_deg: 47.661031102888721, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.2016130217552226, intercept_m: 0.018458021279477918, angle_deg: 50.232275657013254, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 21, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.0687563792345984, intercept_m: 0.015882837011800301, angle_deg: 46.90355946775815, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.86020881437095376, intercept_m: 0.01425707344571828, angle_deg: 40.702407877359839, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.1001482432424481, intercept_m: 0.016201620833414674, angle_deg: 47.730154018995911, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 7, n_inliers: 5, iterations: 17, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.80278752449383217, intercept_m: 0.013492257477044921, angle_deg: 38.757062130522243, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 17, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.0013232903150642, intercept_m: 0.01482800627572997, angle_deg: 45.037884403505117, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.89596835889626614, intercept_m: 0.01401099966215859, angle_deg: 41.859334241949753, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.78684006604501877, intercept_m: 0.012505177804010562, angle_deg: 38.197086429414298, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.90089999932766318, intercept_m: 0.013943709586019225, angle_deg: 42.015689342537705, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.91548213417161062, intercept_m: 0.014260714203140002, angle_deg: 42.47354570778473, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 18, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.93741553390354737, intercept_m: 0.014299849454656762, angle_deg: 43.149813897766592, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 20, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.9253566533468538, intercept_m: 0.014328416066720286, angle_deg: 42.779835751770349, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 6, iterations: 16, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.87030304087693233, intercept_m: 0.013443984806320008, angle_deg: 41.033150269130893, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 21, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.94848994778232509, intercept_m: 0.014462881529043764, angle_deg: 43.485688174619575, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.1232047654459947, intercept_m: 0.01554567408352471, angle_deg: 48.321020171292226, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 25, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.3102100435878665, intercept_m: 0.01803482082446483, angle_deg: 52.647808465066078, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 19, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.0516923845186898, intercept_m: 0.014724911391510401, angle_deg: 46.443261685477125, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.45584221852131, intercept_m: 0.019713694068629474, angle_deg: 55.515309244914882, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.0326826358440049, intercept_m: 0.014611526504446869, angle_deg: 45.921154991293932, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 37, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.4107282599127158, intercept_m: 0.019337740185545828, angle_deg: 54.668936429168838, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
  profile:
    - [0.00037500000000000001, 0.0099309629692483203]
    - [0.0011250000000000001, 0.010277610551014177]
    - [0.0018749999999999999, 0.010463125976574034]
    - [0.0026250000000000002, 0.010536512378277156]
    - [0.003375, 0.0094796595640959883]
    - [0.0041250000000000002, 0.0096913872821178457]
    - [0.004875, 0.0093947776155353172]
    - [0.0056249999999999998, 0.0089912135664448264]
    - [0.0063750000000000005, 0.0078544145112267334]
    - [0.0071250000000000003, 0.0080481504756172162]
    - [0.0078750000000000001, 0.0074272222605613397]
    - [0.0086250000000000007, 0.0066371547560292185]
    - [0.0093749999999999997, 0.0059526792489926223]
    - [0.010125, 0.004978297215605128]
    - [0.010875000000000001, 0.0040297625987204726]
    - [0.011625, 0.0033117876191745663]
    - [0.012375000000000001, 0.0020905231606201131]
