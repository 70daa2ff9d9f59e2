ok: true
error: ""
angle_deg: 36.551624609581161
angle_std_deg: 7.4110007505447921
particles: 1000
simulated_time: 0.43930538766230931
wall_time: 136.92450945100001
steps: 64240
warnings:
  - "measurement: 4 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 36.551624609581161
  angle_of_repose_std_deg: 7.4110007505447921
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.39138116355371622
  funnel_outlet_height_m: 0.015279512444860911
  kinetic_energy_per_particle_j: 7.2890459849749585e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.0091767669622117663
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.013066927704671468
  profile_angle_deg: 38.543006951197206
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 68
  simulated_time_s: 0.43930538766230931
  steps: 64240
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 136.92450945100001
measurement:
  mean_deg: 36.551624609581161
  std_deg: 7.4110007505447921
  profile_angle_deg: 38.543006951197206
  d50_m: 0.0015
  apex_z_m: 0.0091767669622117663
  pile_height_m: 0.0091767669622117663
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0061767669622117662
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 68
  n_sides_skipped: 4
  representative_section: 24
  representative_azimuth_rad: 2.0943951023931953
  side_angles_deg: [39.662944309239414, 37.540847240877625, 35.63997818945311, 41.93943823388998, 34.610398933146868, 43.632541818991875, 31.826447618060577, 48.022000974392107, 28.853459799334985, 48.022000974392107, 36.32931194090947, 40.083129099362253, 40.156794345186967, 33.832852637130095, 32.586289774758022, 38.120865474188491, 33.144213759803577, 31.57187245692657, 35.694958339283083, 35.238898795646584, 37.210272048642643, 29.115233800611865, 31.158287525106967, 29.115233800611865, 29.765207534120496, 31.804322567548244, 33.701901489524538, 37.902510569281816, 33.309310616965874, 44.263602296465898, 5.7363110390908876, 46.909223448850916, 37.693279641211014, 43.614399957786844, 44.157572647783724, 41.860615295382381, 36.729081506933071, 45.167370386773982, 27.504429476679441, 47.944296900777061, 33.199687744735293, 43.936459080405321, 29.360594717675728, 39.047559093737291, 30.2322293194167, 41.516013232472531, 28.133378391645792, 38.472593987522316, 26.664973881179186, 39.083531010974909, 26.664973881179186, 36.851031700880377, 32.554211342095179, 29.923168587729467, 33.487055807751283, 31.077693231708079, 31.900521453245631, 52.118491832263913, 34.172039757260322, 42.330452148500598, 30.242678263866896, 50.847200422254552, 33.423150834810542, 50.073323630647586, 36.200989590532814, 42.979746383519505, 37.277532037523571, 42.567484820861445]
  warnings:
    - "4 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.82912406408367734, intercept_m: 0.013077994108444792, angle_deg: 39.662944309239414, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 24, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.76846028696625512, intercept_m: 0.0125090328003133, angle_deg: 37.540847240877625, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.7169855977436238, intercept_m: 0.011612192001041384, angle_deg: 35.63997818945311, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.89849192048351256, intercept_m: 0.013633121010313855, angle_deg: 41.93943823388998, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.69012169447973271, intercept_m: 0.011284844416128634, angle_deg: 34.610398933146868, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.95337073501187652, intercept_m: 0.015108026364660396, angle_deg: 43.632541818991875, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.62066550333964554, intercept_m: 0.010826796299088406, angle_deg: 31.826447618060577, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.1114705058925824, intercept_m: 0.016490282443472642, angle_deg: 48.022000974392107, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.55097032135773916, intercept_m: 0.010362116973626557, angle_deg: 28.853459799334985, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.1114705058925824, intercept_m: 0.016490282443472642, angle_deg: 48.022000974392107, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.73536096688714925, intercept_m: 0.0124673092799717, angle_deg: 36.32931194090947, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.84157506807521887, intercept_m: 0.013778153394092104, angle_deg: 40.083129099362253, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.8437737453567421, intercept_m: 0.013796198088216477, angle_deg: 40.156794345186967, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.67027232161254802, intercept_m: 0.011749592640617828, angle_deg: 33.832852637130095, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.63918957591228998, intercept_m: 0.011372373806313211, angle_deg: 32.586289774758022, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 44, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.78468839455194617, intercept_m: 0.013016356322486135, angle_deg: 38.120865474188491, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.65299196162535589, intercept_m: 0.01148766773014219, angle_deg: 33.144213759803577, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 24, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.61452758991299727, intercept_m: 0.011096680559690377, angle_deg: 31.57187245692657, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.71843947519639384, intercept_m: 0.011854901588613444, angle_deg: 35.694958339283083, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.70643964115534053, intercept_m: 0.012073016737869081, angle_deg: 35.238898795646584, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.75932392424463291, intercept_m: 0.012484445453047071, angle_deg: 37.210272048642643, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.55694115976976932, intercept_m: 0.010634909362428079, angle_deg: 29.115233800611865, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.60462692399865858, intercept_m: 0.011057225991617846, angle_deg: 31.158287525106967, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.55694115976976932, intercept_m: 0.010634909362428079, angle_deg: 29.115233800611865, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.57189926655358281, intercept_m: 0.010959473352415924, angle_deg: 29.765207534120496, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.62013071969847866, intercept_m: 0.011727524195816486, angle_deg: 31.804322567548244, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 20, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.66696504566230053, intercept_m: 0.011922716503394, angle_deg: 33.701901489524538, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.77854913516038005, intercept_m: 0.013397248514514931, angle_deg: 37.902510569281816, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.65710986530426652, intercept_m: 0.011779229586317467, angle_deg: 33.309310616965874, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.97461967566746588, intercept_m: 0.015498571566812881, angle_deg: 44.263602296465898, r_min_m: 0.010125, r_max_m: 0.013875, n_points: 6, n_inliers: 5, iterations: 33, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.10045337106062059, intercept_m: 0.0050127310186349359, angle_deg: 5.7363110390908876, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.0689681730211049, intercept_m: 0.016674105181739816, angle_deg: 46.909223448850916, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.77270049027233112, intercept_m: 0.012526557877757706, angle_deg: 37.693279641211014, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.95276648745342385, intercept_m: 0.015139123817173214, angle_deg: 43.614399957786844, r_min_m: 0.010125, r_max_m: 0.013875, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.97101777887508389, intercept_m: 0.014724796603767571, angle_deg: 44.157572647783724, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.89600866687836345, intercept_m: 0.014316471633398551, angle_deg: 41.860615295382381, r_min_m: 0.010125, r_max_m: 0.013875, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.74616689329226316, intercept_m: 0.012114598966522725, angle_deg: 36.729081506933071, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.0058594617563634, intercept_m: 0.016099904054009889, angle_deg: 45.167370386773982, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.52066531341581745, intercept_m: 0.0097062641556613961, angle_deg: 27.504429476679441, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.1084434806234864, intercept_m: 0.017037412323183072, angle_deg: 47.944296900777061, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.65437388003403285, intercept_m: 0.010776735696631344, angle_deg: 33.199687744735293, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.96354786681376248, intercept_m: 0.015482563528052216, angle_deg: 43.936459080405321, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.56256527958494273, intercept_m: 0.0098309781388629548, angle_deg: 29.360594717675728, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 19, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.8111593345387812, intercept_m: 0.013604029785488355, angle_deg: 39.047559093737291, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 5, iterations: 22, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.58276719664465626, intercept_m: 0.010294833316094333, angle_deg: 30.2322293194167, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.8852236341092472, intercept_m: 0.013902906082766623, angle_deg: 41.516013232472531, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.53469915954332259, intercept_m: 0.010008597612269752, angle_deg: 28.133378391645792, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 6, iterations: 32, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.7946552434077343, intercept_m: 0.012960022216717465, angle_deg: 38.472593987522316, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.50218188001987574, intercept_m: 0.010059279221027255, angle_deg: 26.664973881179186, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.8122007916428069, intercept_m: 0.013138840521867911, angle_deg: 39.083531010974909, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.50218188001987574, intercept_m: 0.010059279221027255, angle_deg: 26.664973881179186, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.74948563816777236, intercept_m: 0.012342176863276653, angle_deg: 36.851031700880377, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 18, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.63840123959300055, intercept_m: 0.011590187606711039, angle_deg: 32.554211342095179, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 7, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.57556370313505067, intercept_m: 0.011083868900058982, angle_deg: 29.923168587729467, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.66156071767152413, intercept_m: 0.011808090133569191, angle_deg: 33.487055807751283, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.60270769017343873, intercept_m: 0.011471166262985265, angle_deg: 31.077693231708079, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.62245780701601905, intercept_m: 0.011257484240648425, angle_deg: 31.900521453245631, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.2854122144561924, intercept_m: 0.019193519252920489, angle_deg: 52.118491832263913, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.67888615182932432, intercept_m: 0.011901835624877642, angle_deg: 34.172039757260322, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.9109020079720781, intercept_m: 0.014579646073666503, angle_deg: 42.330452148500598, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 32, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.58301152664622979, intercept_m: 0.010874716651314686, angle_deg: 30.242678263866896, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 7, iterations: 35, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.2281855106983961, intercept_m: 0.017692106402075292, angle_deg: 50.847200422254552, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.65995839920975763, intercept_m: 0.011861992841431442, angle_deg: 33.423150834810542, r_min_m: 0.0086250000000000007, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 7, iterations: 19, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.1948556471765144, intercept_m: 0.017453670819848929, angle_deg: 50.073323630647586, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 46, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.73191588520711248, intercept_m: 0.012742298459633407, angle_deg: 36.200989590532814, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.93185442021844789, intercept_m: 0.014437619389290033, angle_deg: 42.979746383519505, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.76117632814454117, intercept_m: 0.012876739802720036, angle_deg: 37.277532037523571, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.91850033048369351, intercept_m: 0.014269822284995681, angle_deg: 42.567484820861445, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
  profile:
    - [0.00037500000000000001, 0.0079747964377456307]
    - [0.0011250000000000001, 0.0080163682153090044]
    - [0.0018749999999999999, 0.0081342623799445755]
    - [0.0026250000000000002, 0.0081915333311923504]
    - [0.003375, 0.0083854883098521266]
    - [0.0041250000000000002, 0.0082003048615844915]
    - [0.004875, 0.0079614198028372645]
    - [0.0056249999999999998, 0.007452062820125064]
    - [0.0063750000000000005, 0.0072705857299009309]
    - [0.0071250000000000003, 0.0067264281506262498]
    - [0.0078750000000000001, 0.0064784006866588492]
    - [0.0086250000000000007, 0.0062141795634964858]
    - [0.0093749999999999997, 0.0053440129478379457]
    - [0.010125, 0.0051114300142433506]
    - [0.010875000000000001, 0.0045293429024623553]
    - [0.011625, 0.0041295742948547097]
    - [0.012375000000000001, 0.0034558407477194106]
    - [0.013125, 0.0025000207920535152]
    - [0.013875, 0.0018894828580215959]
