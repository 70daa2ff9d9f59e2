ok: true
error: ""
angle_deg: 49.617413185097945
angle_std_deg: 4.9532587051715078
particles: 1000
simulated_time: 0.68292019354914235
wall_time: 132.63279792200001
steps: 99864
warnings:
  []
metrics:
  angle_of_repose_deg: 49.617413185097945
  angle_of_repose_std_deg: 4.9532587051715078
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.61502754272808435
  funnel_outlet_height_m: 0.018538412606046158
  kinetic_energy_per_particle_j: 8.3635307342988305e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.013009278442348763
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011748585620333051
  profile_angle_deg: 49.530339285068642
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.68292019354914235
  steps: 99864
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 132.63279792200001
measurement:
  mean_deg: 49.617413185097945
  std_deg: 4.9532587051715078
  profile_angle_deg: 49.530339285068642
  d50_m: 0.0015
  apex_z_m: 0.013009278442348763
  pile_height_m: 0.013009278442348763
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.010009278442348762
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 25
  representative_azimuth_rad: 2.1816615649929121
  side_angles_deg: [45.87116187299344, 50.202975209081565, 45.437179984268703, 47.721441999983561, 49.341081800982991, 57.891950211743485, 45.75336100414161, 57.313703334362458, 53.080653357370686, 56.155516056979948, 49.573895901901622, 44.653103443659361, 49.614159699227358, 44.524619600054272, 51.512976734107177, 49.771985688109538, 49.470054021058345, 46.707039596488613, 47.480088199890538, 39.89111161816372, 47.049983119973582, 45.184505387573608, 44.158042238228397, 42.231385879435052, 47.100972101917463, 51.18939505320364, 49.502826152949886, 49.196277280364185, 49.444460705059313, 53.227735471883882, 53.579574918859855, 52.09926656243649, 53.037410945695576, 50.522665204575425, 57.26742892372279, 51.284336094115623, 56.891218821218267, 51.186663200917359, 57.211374707939839, 51.284067972584047, 57.211374707939839, 51.344657112987399, 56.802092895501573, 51.980919311518846, 56.992119127330554, 44.111178174360333, 54.166876321198906, 37.671876408530217, 53.526011415450974, 60.929526922579839, 48.506953766176125, 51.128235857485841, 50.714088577376693, 54.1401189345953, 53.241374144086365, 52.099307427096804, 48.526857203918013, 50.264946963325912, 52.047815588285722, 50.363369824142964, 49.859169306979112, 42.607567744669858, 48.892095672821625, 40.173485132526295, 45.36499899004248, 41.404735261636034, 50.953856620275985, 40.701845679404862, 49.572533295443087, 43.337301682207396, 49.385267635012326, 39.813541544920866]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.0308812034310251, intercept_m: 0.014567071509792664, angle_deg: 45.87116187299344, r_min_m: 0.0041250000000000002, r_max_m: 0.010875000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.2003640182371105, intercept_m: 0.017366354800460053, angle_deg: 50.202975209081565, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 14, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.0153780971600779, intercept_m: 0.014698699544231324, angle_deg: 45.437179984268703, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.0998122118083915, intercept_m: 0.015474611973629919, angle_deg: 47.721441999983561, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.1642948304155372, intercept_m: 0.016049421404109008, angle_deg: 49.341081800982991, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.5936391729444526, intercept_m: 0.019963490643942587, angle_deg: 57.891950211743485, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.0266491961557989, intercept_m: 0.015004070309511645, angle_deg: 45.75336100414161, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.5584798510444193, intercept_m: 0.0196319741021584, angle_deg: 57.313703334362458, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 5, iterations: 31, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.3309387332620437, intercept_m: 0.017708828459058579, angle_deg: 53.080653357370686, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.4912762521955387, intercept_m: 0.019310667617973482, angle_deg: 56.155516056979948, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 18, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.1739119909904001, intercept_m: 0.017225387367848951, angle_deg: 49.573895901901622, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.98796375209287512, intercept_m: 0.015526140798997355, angle_deg: 44.653103443659361, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.175584525576876, intercept_m: 0.017228324652322092, angle_deg: 49.614159699227358, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.98354226505052378, intercept_m: 0.015535719242274419, angle_deg: 44.524619600054272, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 23, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.2577569103762103, intercept_m: 0.018021803450629075, angle_deg: 51.512976734107177, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.1821672730250397, intercept_m: 0.017475243351179223, angle_deg: 49.771985688109538, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.1696111647988459, intercept_m: 0.017270552467203572, angle_deg: 49.470054021058345, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0614354771770098, intercept_m: 0.016498187618837586, angle_deg: 46.707039596488613, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.0905473751034853, intercept_m: 0.016011653487407341, angle_deg: 47.480088199890538, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.83586623073732103, intercept_m: 0.013940744601041513, angle_deg: 39.89111161816372, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.0742460401632319, intercept_m: 0.016312677827630351, angle_deg: 47.049983119973582, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.0064612821278023, intercept_m: 0.015195466557216339, angle_deg: 45.184505387573608, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.97103370261416733, intercept_m: 0.015374605502561218, angle_deg: 44.158042238228397, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.90774329540375331, intercept_m: 0.01493871549393793, angle_deg: 42.231385879435052, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.076164778814928, intercept_m: 0.016055106976713616, angle_deg: 47.100972101917463, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.2432778588264202, intercept_m: 0.018539833045532306, angle_deg: 51.18939505320364, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 20, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.1709665185507403, intercept_m: 0.017414038410057033, angle_deg: 49.502826152949886, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.1583589838351402, intercept_m: 0.017289199752607148, angle_deg: 49.196277280364185, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.1685539650971617, intercept_m: 0.017387361739831287, angle_deg: 49.444460705059313, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.3380775039236401, intercept_m: 0.019249762225786268, angle_deg: 53.227735471883882, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.3553551718030998, intercept_m: 0.019095791715313545, angle_deg: 53.579574918859855, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.284522639252635, intercept_m: 0.018779573238833783, angle_deg: 52.09926656243649, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.3288491955335096, intercept_m: 0.018544871781076954, angle_deg: 53.037410945695576, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.2140751968485828, intercept_m: 0.01791697512694088, angle_deg: 50.522665204575425, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.5557140448688844, intercept_m: 0.020444809763491004, angle_deg: 57.26742892372279, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.2475049479947851, intercept_m: 0.018110227419781643, angle_deg: 51.284336094115623, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 6, iterations: 22, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.5334831183935036, intercept_m: 0.02011527206853559, angle_deg: 56.891218821218267, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.2431564856116282, intercept_m: 0.018178593783004775, angle_deg: 51.186663200917359, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.5523729972940987, intercept_m: 0.020215713507559203, angle_deg: 57.211374707939839, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.2474929857410981, intercept_m: 0.018223630400658958, angle_deg: 51.284067972584047, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.5523729972940987, intercept_m: 0.020215713507559203, angle_deg: 57.211374707939839, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.2501997288122189, intercept_m: 0.018230555821096839, angle_deg: 51.344657112987399, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.5282820160917532, intercept_m: 0.020332585757238571, angle_deg: 56.802092895501573, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.2790634140802473, intercept_m: 0.01840249834544232, angle_deg: 51.980919311518846, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 13, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.5394013651500411, intercept_m: 0.020455292710739162, angle_deg: 56.992119127330554, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.96944579765907868, intercept_m: 0.0160273326079261, angle_deg: 44.111178174360333, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.3848460135842784, intercept_m: 0.019762296617178255, angle_deg: 54.166876321198906, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.77210406738933479, intercept_m: 0.014332490313557466, angle_deg: 37.671876408530217, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 25, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.3527063424452801, intercept_m: 0.019544994616944224, angle_deg: 53.526011415450974, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 18, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.7988262496248273, intercept_m: 0.022508388284282362, angle_deg: 60.929526922579839, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.1305708435520159, intercept_m: 0.017171015947647146, angle_deg: 48.506953766176125, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.2405640619324811, intercept_m: 0.017971429737171769, angle_deg: 51.128235857485841, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 10, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.2223743743181181, intercept_m: 0.018140640962235766, angle_deg: 50.714088577376693, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.3834842691576832, intercept_m: 0.018936199104348215, angle_deg: 54.1401189345953, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 25, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.3387419538887033, intercept_m: 0.019078812940404925, angle_deg: 53.241374144086365, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.2845245292938392, intercept_m: 0.017117678207073671, angle_deg: 52.099307427096804, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.1313625534981178, intercept_m: 0.016794067189483789, angle_deg: 48.526857203918013, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.2030075277118808, intercept_m: 0.016235070648215028, angle_deg: 50.264946963325912, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 23, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.2821457112055692, intercept_m: 0.017986543753740439, angle_deg: 52.047815588285722, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 18, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.2072200912705124, intercept_m: 0.015932270945527648, angle_deg: 50.363369824142964, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.185822014518261, intercept_m: 0.017427987403457513, angle_deg: 49.859169306979112, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.91979093380465982, intercept_m: 0.013399561149283817, angle_deg: 42.607567744669858, r_min_m: 0.003375, r_max_m: 0.011625, n_points: 12, n_inliers: 9, iterations: 42, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.1460023337656016, intercept_m: 0.017150220681009493, angle_deg: 48.892095672821625, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.84427257596138749, intercept_m: 0.012981860308260686, angle_deg: 40.173485132526295, r_min_m: 0.0041250000000000002, r_max_m: 0.010875000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.0128227280898461, intercept_m: 0.016291301050169474, angle_deg: 45.36499899004248, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 24, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.88176548561474155, intercept_m: 0.013351244191882494, angle_deg: 41.404735261636034, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 17, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.2328656812149659, intercept_m: 0.018109298167751319, angle_deg: 50.953856620275985, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.86019174167802104, intercept_m: 0.013107359194891654, angle_deg: 40.701845679404862, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.1738554373971255, intercept_m: 0.017350519464531009, angle_deg: 49.572533295443087, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 21, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.94358225977359611, intercept_m: 0.013660485885636797, angle_deg: 43.337301682207396, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.166113060943063, intercept_m: 0.017297528985938355, angle_deg: 49.385267635012326, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 21, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.83356907591745744, intercept_m: 0.012738301392070182, angle_deg: 39.813541544920866, r_min_m: 0.003375, r_max_m: 0.011625, n_points: 12, n_inliers: 12, iterations: 8, converged: true}
  profile:
    - [0.00037500000000000001, 0.012162393672907831]
    - [0.0011250000000000001, 0.012234241624018066]
    - [0.0018749999999999999, 0.011836592837334906]
    - [0.0026250000000000002, 0.012149472618836582]
    - [0.003375, 0.011519761862777452]
    - [0.0041250000000000002, 0.011237352332609266]
    - [0.004875, 0.010503968179998921]
    - [0.0056249999999999998, 0.0096306253138322868]
    - [0.0063750000000000005, 0.00962528394225526]
    - [0.0071250000000000003, 0.0084810650682365166]
    - [0.0078750000000000001, 0.0078464443709019959]
    - [0.0086250000000000007, 0.007073657044219599]
    - [0.0093749999999999997, 0.0062686535819263933]
    - [0.010125, 0.0051362483376703686]
    - [0.010875000000000001, 0.0039023271464142853]
    - [0.011625, 0.0031308954341319221]
    - [0.012375000000000001, 0.0028173991705114994]
    - [0.013125, 0.0016986964825008385]
