ok: true
error: ""
angle_deg: 51.613533540463393
angle_std_deg: 8.9810376908117959
particles: 1000
simulated_time: 0.51518540916770494
wall_time: 28.615478154000002
steps: 75336
warnings:
  - "measurement: 1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 51.613533540463393
  angle_of_repose_std_deg: 8.9810376908117959
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.45128644368945758
  funnel_outlet_height_m: 0.018762317055438581
  kinetic_energy_per_particle_j: 8.6558176762006856e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.012285507829369987
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011644221308444348
  profile_angle_deg: 53.539374706549467
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 71
  simulated_time_s: 0.51518540916770494
  steps: 75336
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 28.615478154000002
measurement:
  mean_deg: 51.613533540463393
  std_deg: 8.9810376908117959
  profile_angle_deg: 53.539374706549467
  d50_m: 0.0015
  apex_z_m: 0.012285507829369987
  pile_height_m: 0.012285507829369987
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0092855078293699878
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 71
  n_sides_skipped: 1
  representative_section: 4
  representative_azimuth_rad: 0.3490658503988659
  side_angles_deg: [53.531212005799816, 57.396363905895129, 57.119231267902215, 57.396363905895129, 55.351064494153242, 55.376624592081271, 51.199675583450556, 52.698076380003059, 51.278285514885113, 51.285350409319157, 50.930152003882178, 47.357443188297609, 48.687989705726899, 51.488154610884465, 53.202839375541572, 50.959981876082324, 45.203894162433158, 46.753292004529726, 44.840673559138956, 47.866664065838378, 45.091086820213739, 47.722230922182163, 7.180210664130275, 57.597418811007536, 51.519813491803767, 58.063531498915196, 55.43065902355594, 49.367348713562031, 50.115218693321268, 54.96224043014233, 50.185790889961005, 49.326632468785988, 42.868230743397532, 48.883646078116946, 45.190551835449931, 45.987181253780577, 44.973451508712991, 34.517837702613804, 44.665338789327535, 28.706631829241406, 55.123074349668634, 27.464371137871854, 55.123074349668634, 40.721146633748873, 62.265338413956783, 51.22894673426169, 62.265338413956783, 55.139156938635551, 58.369113231157627, 55.139156938635551, 56.491165026671474, 61.36789679313776, 52.130761446337118, 58.579104378326036, 48.939289456949716, 51.569924232317099, 57.506032174570791, 52.801068059956599, 54.979484518113175, 62.312135953966298, 56.314997629159066, 63.157371678475137, 60.237037758752535, 57.163537783899571, 60.533594996731807, 57.163537783899571, 63.800538529623807, 51.648279916913545, 64.09958737130107, 47.467809387188865, 61.180624575085453]
  warnings:
    - "1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.3529632289566609, intercept_m: 0.017895966546613361, angle_deg: 53.531212005799816, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.5634378146127796, intercept_m: 0.02105412759364415, angle_deg: 57.396363905895129, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 25, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.5469028870956514, intercept_m: 0.020147072419895273, angle_deg: 57.119231267902215, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.5634378146127796, intercept_m: 0.02105412759364415, angle_deg: 57.396363905895129, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 25, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.4469370304982219, intercept_m: 0.020019829697868405, angle_deg: 55.351064494153242, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.4483180132369615, intercept_m: 0.019707695276838969, angle_deg: 55.376624592081271, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 21, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.2437347405641241, intercept_m: 0.017824708761118361, angle_deg: 51.199675583450556, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 7, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.312596214825035, intercept_m: 0.018081891168349736, angle_deg: 52.698076380003059, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 24, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.2472350351229768, intercept_m: 0.017947495919544414, angle_deg: 51.278285514885113, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 4, iterations: 24, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.2475502029749388, intercept_m: 0.017508271286405353, angle_deg: 51.285350409319157, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.2318236466436046, intercept_m: 0.017654396124131042, angle_deg: 50.930152003882178, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 4, iterations: 24, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.0858719694945647, intercept_m: 0.015748512414637712, angle_deg: 47.357443188297609, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.1377950112887643, intercept_m: 0.017045448728454253, angle_deg: 48.687989705726899, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.256638945959943, intercept_m: 0.017644901404963369, angle_deg: 51.488154610884465, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 21, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.3368657046696732, intercept_m: 0.019052474426372774, angle_deg: 53.202839375541572, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 24, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.2331351150358054, intercept_m: 0.017804267383995296, angle_deg: 50.959981876082324, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.0071426972485231, intercept_m: 0.015786954677211456, angle_deg: 45.203894162433158, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0631536986827739, intercept_m: 0.016116790249811525, angle_deg: 46.753292004529726, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.99445386627517318, intercept_m: 0.01579520619728975, angle_deg: 44.840673559138956, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 17, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.1054283052078451, intercept_m: 0.016472719490513148, angle_deg: 47.866664065838378, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.0031845952765173, intercept_m: 0.015786221882742601, angle_deg: 45.091086820213739, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.0998426367117564, intercept_m: 0.016788824812645011, angle_deg: 47.722230922182163, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 4, iterations: 8, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.12597849257180768, intercept_m: 0.007281598355742297, angle_deg: 7.180210664130275, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.5755909619393349, intercept_m: 0.021634791558425657, angle_deg: 57.597418811007536, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.2580650453406819, intercept_m: 0.017047493486117359, angle_deg: 51.519813491803767, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.6042901855695533, intercept_m: 0.02183204029923325, angle_deg: 58.063531498915196, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.4512433140495358, intercept_m: 0.018811528306818873, angle_deg: 55.43065902355594, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.1653753101105726, intercept_m: 0.017023243631797292, angle_deg: 49.367348713562031, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.1966323358603803, intercept_m: 0.017073332101823407, angle_deg: 50.115218693321268, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.4261467016317535, intercept_m: 0.019386007379980537, angle_deg: 54.96224043014233, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.1996322076196488, intercept_m: 0.017128214527972651, angle_deg: 50.185790889961005, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.1637009541574499, intercept_m: 0.016628189424397439, angle_deg: 49.326632468785988, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.92822459601095064, intercept_m: 0.015192240775474141, angle_deg: 42.868230743397532, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 23, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.1456612383967115, intercept_m: 0.016577727281480721, angle_deg: 48.883646078116946, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.006673733669919, intercept_m: 0.016193082314711227, angle_deg: 45.190551835449931, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.0350667817351944, intercept_m: 0.015533575944112645, angle_deg: 45.987181253780577, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.99907371196842865, intercept_m: 0.016154004517257611, angle_deg: 44.973451508712991, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.68773944009072119, intercept_m: 0.01288000178875991, angle_deg: 34.517837702613804, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.98838582560700894, intercept_m: 0.016073641578776405, angle_deg: 44.665338789327535, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 19, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.54763445888173146, intercept_m: 0.011793139554686893, angle_deg: 28.706631829241406, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.4346973436770325, intercept_m: 0.020421603094675923, angle_deg: 55.123074349668634, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.51977695254611211, intercept_m: 0.011681897071443674, angle_deg: 27.464371137871854, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.4346973436770325, intercept_m: 0.020421603094675923, angle_deg: 55.123074349668634, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.86077803340378256, intercept_m: 0.014649337086719586, angle_deg: 40.721146633748873, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.9019228205839838, intercept_m: 0.024089965640238676, angle_deg: 62.265338413956783, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.2450367108074181, intercept_m: 0.017967137060034603, angle_deg: 51.22894673426169, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 27, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.9019228205839838, intercept_m: 0.024089965640238676, angle_deg: 62.265338413956783, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.4355561522584936, intercept_m: 0.020379599395975573, angle_deg: 55.139156938635551, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 7, n_inliers: 5, iterations: 20, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.6235151112792887, intercept_m: 0.021533800444475355, angle_deg: 58.369113231157627, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.4355561522584936, intercept_m: 0.020379599395975573, angle_deg: 55.139156938635551, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 7, n_inliers: 5, iterations: 20, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.5103291330990845, intercept_m: 0.019832743483385751, angle_deg: 56.491165026671474, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.8316870590683998, intercept_m: 0.023327398312175097, angle_deg: 61.36789679313776, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.2859803447622065, intercept_m: 0.017677579269171802, angle_deg: 52.130761446337118, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.6369202813702011, intercept_m: 0.020989354201512475, angle_deg: 58.579104378326036, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.1479095870790215, intercept_m: 0.0161537854299388, angle_deg: 48.939289456949716, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 23, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.2603263809931908, intercept_m: 0.017396488870994046, angle_deg: 51.569924232317099, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.5700503226653277, intercept_m: 0.020296821529073326, angle_deg: 57.506032174570791, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 32, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.3175023440652047, intercept_m: 0.01830669590725047, angle_deg: 52.801068059956599, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.4270601931547797, intercept_m: 0.018598507482703631, angle_deg: 54.979484518113175, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.9056999749513766, intercept_m: 0.023689618869255625, angle_deg: 62.312135953966298, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 3, iterations: 19, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.50028734991638, intercept_m: 0.019408659438487828, angle_deg: 56.314997629159066, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 28, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.9760090912100632, intercept_m: 0.024534993545664831, angle_deg: 63.157371678475137, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.7487186962681469, intercept_m: 0.022151797091055945, angle_deg: 60.237037758752535, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.5495297477008882, intercept_m: 0.020608530622481754, angle_deg: 57.163537783899571, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.7699146255084195, intercept_m: 0.022338200326154283, angle_deg: 60.533594996731807, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 9, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.5495297477008882, intercept_m: 0.020608530622481754, angle_deg: 57.163537783899571, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -2.032316566527669, intercept_m: 0.024097817954653239, angle_deg: 63.800538529623807, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.2638723302397321, intercept_m: 0.018355477891541506, angle_deg: 51.648279916913545, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -2.059380972667344, intercept_m: 0.024273177377210093, angle_deg: 64.09958737130107, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.0900783066083222, intercept_m: 0.017375295829493924, angle_deg: 47.467809387188865, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 9, iterations: 17, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.8175370792650309, intercept_m: 0.022326178051953676, angle_deg: 61.180624575085453, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 3, iterations: 10, converged: true}
  profile:
    - [0.00037500000000000001, 0.010915207624206717]
    - [0.0011250000000000001, 0.011311998257771282]
    - [0.0018749999999999999, 0.011463084417931436]
    - [0.0026250000000000002, 0.011410700238793285]
    - [0.003375, 0.011144490894146391]
    - [0.0041250000000000002, 0.011227288893816474]
    - [0.004875, 0.010999742593052718]
    - [0.0056249999999999998, 0.010221775086370441]
    - [0.0063750000000000005, 0.0096571691189877833]
    - [0.0071250000000000003, 0.008724938626463714]
    - [0.0078750000000000001, 0.0080235349514824542]
    - [0.0086250000000000007, 0.0069251800797310581]
    - [0.0093749999999999997, 0.0062340027755176611]
    - [0.010125, 0.0053062737024150933]
    - [0.010875000000000001, 0.0039290052033239308]
    - [0.011625, 0.0028022604731466061]
    - [0.012375000000000001, 0.0018197046592726431]
