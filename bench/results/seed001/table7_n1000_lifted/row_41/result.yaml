ok: true
error: ""
angle_deg: 58.074807234598531
angle_std_deg: 8.561348049092075
particles: 1000
simulated_time: 0.69889493491880306
wall_time: 110.02402877599999
steps: 102200
warnings:
  - "measurement: 3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 3 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 58.074807234598531
  angle_of_repose_std_deg: 8.561348049092075
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.61103385738566918
  funnel_outlet_height_m: 0.02022232449998369
  kinetic_energy_per_particle_j: 8.4563476851313112e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.013476746224821137
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012561634014384253
  profile_angle_deg: 58.638406380074251
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 69
  simulated_time_s: 0.69889493491880306
  steps: 102200
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 110.02402877599999
measurement:
  mean_deg: 58.074807234598531
  std_deg: 8.561348049092075
  profile_angle_deg: 58.638406380074251
  d50_m: 0.0015
  apex_z_m: 0.013476746224821137
  pile_height_m: 0.013476746224821137
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.010476746224821136
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 69
  n_sides_skipped: 3
  representative_section: 9
  representative_azimuth_rad: 0.78539816339744828
  side_angles_deg: [56.671040203187673, 60.147760713812559, 48.975236744579441, 55.22768006675237, 43.244664222555315, 52.466851044820899, 42.476602899239097, 51.523800057343152, 45.537102885494107, 54.885960313513955, 48.688440762280244, 62.339803515861824, 44.983964704115444, 53.018423247077166, 45.526284235387088, 57.835092858779191, 57.7368184329694, 58.090275879635406, 58.444719056321617, 57.580425422791436, 61.005152054955012, 60.795528752508474, 65.427293724062437, 56.698818517529098, 65.469691220521625, 58.710247631109297, 67.039631293963083, 51.597839508816463, 69.762477741924343, 54.512940094891206, 69.977377825375271, 53.53133171796312, 63.757969946888281, 57.070835744286406, 54.26563192714778, 54.290442162895069, 56.171943982651761, 38.725296029575432, 48.812547470805519, 47.068526534550521, 67.894292218337768, 40.540623554613013, 67.386121546906679, 54.131885866742543, 56.096200895322383, 69.146346513262458, 62.037652621473136, 69.313943153634952, 63.677316649373395, 70.061414332458739, 57.814042391688588, 59.122585856506944, 55.605475992793558, 51.88197197065152, 56.283612997700267, 48.986475939660302, 53.089799986442536, 46.823773238481607, 57.908687463180712, 63.50270907003236, 67.14475199065177, 69.872619780543545, 68.42825304478842, 69.874075149306734, 67.718350610177723, 71.613390338450657, 73.34163991905649, 64.429575027064743, 73.34163991905649]
  warnings:
    - "3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 3 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.5206789542419987, intercept_m: 0.020426547667797831, angle_deg: 56.671040203187673, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.7424127592005043, intercept_m: 0.023099913315102256, angle_deg: 60.147760713812559, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 3, iterations: 10, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.1493647545953045, intercept_m: 0.01653934222989125, angle_deg: 48.975236744579441, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.4402956987028421, intercept_m: 0.021209830375635595, angle_deg: 55.22768006675237, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.94053054481844911, intercept_m: 0.014604614545421722, angle_deg: 43.244664222555315, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.3016653689788347, intercept_m: 0.019644620089857109, angle_deg: 52.466851044820899, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.91558021680918933, intercept_m: 0.014590207522372209, angle_deg: 42.476602899239097, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.2582447638912861, intercept_m: 0.01902799546681859, angle_deg: 51.523800057343152, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.0189264020814346, intercept_m: 0.015863494279681943, angle_deg: 45.537102885494107, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.4221152112508264, intercept_m: 0.019039663901598586, angle_deg: 54.885960313513955, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 17, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.1378130753327911, intercept_m: 0.017390447060627354, angle_deg: 48.688440762280244, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.9079386334133752, intercept_m: 0.023577847366969419, angle_deg: 62.339803515861824, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.99944041917511939, intercept_m: 0.01597472906554687, angle_deg: 44.983964704115444, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.3279330054562755, intercept_m: 0.018080843276293085, angle_deg: 53.018423247077166, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0185416189330065, intercept_m: 0.016240545236916454, angle_deg: 45.526284235387088, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.5901321178224703, intercept_m: 0.020715769069035755, angle_deg: 57.835092858779191, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 24, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.5840964126026174, intercept_m: 0.021463847498104528, angle_deg: 57.7368184329694, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 27, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.6059595805014268, intercept_m: 0.020881400682561418, angle_deg: 58.090275879635406, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.6283231109154968, intercept_m: 0.020937258582822273, angle_deg: 58.444719056321617, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.5745585715631829, intercept_m: 0.020416419417943497, angle_deg: 57.580425422791436, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.8044303912949813, intercept_m: 0.022771544441986664, angle_deg: 61.005152054955012, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.7889614837720529, intercept_m: 0.022319501634549582, angle_deg: 60.795528752508474, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -2.1869412534974582, intercept_m: 0.025322603477257247, angle_deg: 65.427293724062437, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 4, iterations: 9, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.5222860983709037, intercept_m: 0.019751650827652449, angle_deg: 56.698818517529098, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 19, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -2.1912272578473799, intercept_m: 0.025653028227027072, angle_deg: 65.469691220521625, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.6453739275518544, intercept_m: 0.020839983614136467, angle_deg: 58.710247631109297, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 20, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -2.3603904018699571, intercept_m: 0.027195007643649977, angle_deg: 67.039631293963083, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.2615882703466992, intercept_m: 0.0180070173650985, angle_deg: 51.597839508816463, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -2.7124375721195859, intercept_m: 0.030001845027528097, angle_deg: 69.762477741924343, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.4026182474108322, intercept_m: 0.020020672753379154, angle_deg: 54.512940094891206, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -2.7441058080968661, intercept_m: 0.030459109479129224, angle_deg: 69.977377825375271, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 4, iterations: 14, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.3529691429589854, intercept_m: 0.019663181381999927, angle_deg: 53.53133171796312, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -2.0285106869862748, intercept_m: 0.024230841164788665, angle_deg: 63.757969946888281, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.5440407677819992, intercept_m: 0.021612344740195581, angle_deg: 57.070835744286406, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.3898871995972046, intercept_m: 0.020025199771479756, angle_deg: 54.26563192714778, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.3911574872426662, intercept_m: 0.019558919983552251, angle_deg: 54.290442162895069, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.4922010101196479, intercept_m: 0.021084602097902611, angle_deg: 56.171943982651761, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.80187619915478148, intercept_m: 0.014532873523240104, angle_deg: 38.725296029575432, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 41, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.1427956692207757, intercept_m: 0.017494533703071483, angle_deg: 48.812547470805519, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 38, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.0749434125174369, intercept_m: 0.017338062608684823, angle_deg: 47.068526534550521, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -2.4619993945073553, intercept_m: 0.030037949250821479, angle_deg: 67.894292218337768, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.85530763697770551, intercept_m: 0.01499876662426191, angle_deg: 40.540623554613013, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -2.4007064893240164, intercept_m: 0.029828222935445986, angle_deg: 67.386121546906679, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.383065623525096, intercept_m: 0.019162551056198816, angle_deg: 54.131885866742543, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 21, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.4879438647058418, intercept_m: 0.019349106039595238, angle_deg: 56.096200895322383, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -2.6251108049987035, intercept_m: 0.031914630157598496, angle_deg: 69.146346513262458, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.8837117872091229, intercept_m: 0.022493078355354704, angle_deg: 62.037652621473136, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -2.6483721623165448, intercept_m: 0.031990278138505336, angle_deg: 69.313943153634952, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -2.0213311768242868, intercept_m: 0.02328511902447631, angle_deg: 63.677316649373395, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -2.7566676154405094, intercept_m: 0.033550205624692131, angle_deg: 70.061414332458739, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 4, iterations: 10, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.588836496522799, intercept_m: 0.018922809666947524, angle_deg: 57.814042391688588, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.6723739615079376, intercept_m: 0.022590058373765039, angle_deg: 59.122585856506944, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.4607626365394411, intercept_m: 0.017908052138183611, angle_deg: 55.605475992793558, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 27, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.2745211789476401, intercept_m: 0.018431914607543207, angle_deg: 51.88197197065152, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.4985081029378675, intercept_m: 0.018442458391288531, angle_deg: 56.283612997700267, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 7, iterations: 46, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.1498201545794962, intercept_m: 0.017494327704438865, angle_deg: 48.986475939660302, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.3313812499039592, intercept_m: 0.017126971634720455, angle_deg: 53.089799986442536, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 14, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0657776715723812, intercept_m: 0.015796933583546318, angle_deg: 46.823773238481607, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 15, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.5946736681008749, intercept_m: 0.019085894354748847, angle_deg: 57.908687463180712, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -2.0059272193600055, intercept_m: 0.025977916828744195, angle_deg: 63.50270907003236, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -2.3724994963740342, intercept_m: 0.024826518087440057, angle_deg: 67.14475199065177, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 4, iterations: 13, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -2.7285874170953881, intercept_m: 0.031352787358730969, angle_deg: 69.872619780543545, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 4, iterations: 50, converged: false}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -2.5293549843087004, intercept_m: 0.028913235186477485, angle_deg: 68.42825304478842, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -2.7288019480211729, intercept_m: 0.031354911660205848, angle_deg: 69.874075149306734, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 4, iterations: 50, converged: false}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -2.4404780397068251, intercept_m: 0.02958913331585384, angle_deg: 67.718350610177723, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -3.0084581851850745, intercept_m: 0.034248695067285236, angle_deg: 71.613390338450657, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 50, converged: false}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -3.341995981067317, intercept_m: 0.039950071922745148, angle_deg: 73.34163991905649, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -2.0899287817922159, intercept_m: 0.025627846730653912, angle_deg: 64.429575027064743, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -3.341995981067317, intercept_m: 0.039950071922745148, angle_deg: 73.34163991905649, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
  profile:
    - [0.00037500000000000001, 0.011929863372155037]
    - [0.0011250000000000001, 0.011912246647607694]
    - [0.0018749999999999999, 0.012127611231060976]
    - [0.0026250000000000002, 0.012508362031130135]
    - [0.003375, 0.012541991346520391]
    - [0.0041250000000000002, 0.012412718184501452]
    - [0.004875, 0.011450271434436138]
    - [0.0056249999999999998, 0.010960727158911557]
    - [0.0063750000000000005, 0.0099128808628181648]
    - [0.0071250000000000003, 0.0097520918634984924]
    - [0.0078750000000000001, 0.0084709234456547995]
    - [0.0086250000000000007, 0.0077175215122881691]
    - [0.0093749999999999997, 0.0062196484535939388]
    - [0.010125, 0.0049337054304384141]
    - [0.010875000000000001, 0.0036269021353716965]
    - [0.011625, 0.0023402597697443398]
    - [0.012375000000000001, 0.0019765817977632875]
    - [0.013125, 0.0015397370181219]
