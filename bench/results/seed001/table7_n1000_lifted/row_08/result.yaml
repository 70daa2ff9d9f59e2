ok: true
error: ""
angle_deg: 40.514125199494998
angle_std_deg: 7.9850046398100734
particles: 1000
simulated_time: 0.4592738143742231
wall_time: 19.423803075999999
steps: 67160
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 40.514125199494998
  angle_of_repose_std_deg: 7.9850046398100734
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.41134959026563001
  funnel_outlet_height_m: 0.016398972354475121
  kinetic_energy_per_particle_j: 7.8678528258576835e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.010795155669185486
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.01234077697379213
  profile_angle_deg: 42.529118446510971
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.4592738143742231
  steps: 67160
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 19.423803075999999
measurement:
  mean_deg: 40.514125199494998
  std_deg: 7.9850046398100734
  profile_angle_deg: 42.529118446510971
  d50_m: 0.0015
  apex_z_m: 0.010795155669185486
  pile_height_m: 0.010795155669185486
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0077951556691854855
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 4
  representative_azimuth_rad: 0.3490658503988659
  side_angles_deg: [31.436522084999865, 39.976427577949771, 34.542932468394064, 39.989094700646461, 37.055520423794654, 37.291018367311537, 40.163024079735273, 37.252372684963468, 41.275854194237674, 39.805954057753105, 44.188853975748309, 43.426591795644562, 44.001881753012455, 40.606125375897847, 30.793789380625714, 45.603396523610783, 24.299786805529017, 33.171600462180166, 29.10520836159591, 39.723818188159122, 28.816748277801121, 36.45848939722859, 30.287927820510738, 35.611881126854243, 24.442792253954313, 37.350844063520128, 23.265942847049185, 41.441206822606929, 30.715998140640043, 51.525846782636918, 34.521712402742772, 45.150535936743822, 41.704801176290502, 35.846843581803007, 43.753255649335536, 36.744681475862365, 43.753255649335536, 36.045837537218212, 55.261049712811833, 37.00529854284197, 55.490930719698859, 27.670930470805914, 55.420432265742519, 34.040458654796964, 49.759449682286096, 28.975681996312833, 50.112390512036725, 49.475711426713112, 49.720473314940051, 47.183805429414875, 50.491047012669185, 43.150007088463724, 50.950769248286868, 47.795545819416191, 48.283639002973885, 47.345428770276271, 43.939754361198347, 49.967900517031836, 44.239312087705812, 47.185116594572868, 34.381200917140319, 50.736974273893871, 32.929414087985506, 47.387771556408644, 36.973985534271584, 47.115343974074015, 38.498607019406492, 46.532549879349055, 40.917769687698026, 26.04542310459934, 41.524104310406678, 49.360362583485575]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.61127787941879463, intercept_m: 0.011547239948156485, angle_deg: 31.436522084999865, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 6, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.83839878329356721, intercept_m: 0.013546394257627202, angle_deg: 39.976427577949771, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.68838478198981545, intercept_m: 0.01202149923696641, angle_deg: 34.542932468394064, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.83877533810118254, intercept_m: 0.013962037641937208, angle_deg: 39.989094700646461, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.75507442357303078, intercept_m: 0.012436144650988325, angle_deg: 37.055520423794654, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.7615481528038327, intercept_m: 0.013579802428322112, angle_deg: 37.291018367311537, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 5, iterations: 16, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.84395990214652639, intercept_m: 0.01356066128480799, angle_deg: 40.163024079735273, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.76048302855906147, intercept_m: 0.013543984480497121, angle_deg: 37.252372684963468, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 12, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.87777506365814717, intercept_m: 0.01382354288983971, angle_deg: 41.275854194237674, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.83334465907780186, intercept_m: 0.014147958435732019, angle_deg: 39.805954057753105, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.9720790781502463, intercept_m: 0.014606819859202366, angle_deg: 44.188853975748309, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.94653253023243789, intercept_m: 0.015101208884865, angle_deg: 43.426591795644562, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.96575224730380427, intercept_m: 0.014487734212628866, angle_deg: 44.001881753012455, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.85728912350017461, intercept_m: 0.014258314880644461, angle_deg: 40.606125375897847, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 23, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.59597273476151258, intercept_m: 0.011396899389122254, angle_deg: 30.793789380625714, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 33, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0212874829830514, intercept_m: 0.01563192710955855, angle_deg: 45.603396523610783, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 19, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.45151283356776484, intercept_m: 0.0099002670132675233, angle_deg: 24.299786805529017, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 23, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.65367397609864442, intercept_m: 0.011780455710297075, angle_deg: 33.171600462180166, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.55671193024088239, intercept_m: 0.011065035638295711, angle_deg: 29.10520836159591, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.83091847257012286, intercept_m: 0.013293164369178739, angle_deg: 39.723818188159122, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.55013537166347659, intercept_m: 0.011044685390948663, angle_deg: 28.816748277801121, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.7388404862338992, intercept_m: 0.012474840207613318, angle_deg: 36.45848939722859, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.58407020729530601, intercept_m: 0.01142509167649799, angle_deg: 30.287927820510738, r_min_m: 0.003375, r_max_m: 0.011625, n_points: 12, n_inliers: 12, iterations: 9, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.7162433803447964, intercept_m: 0.012323589047314376, angle_deg: 35.611881126854243, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 17, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.45452097272575609, intercept_m: 0.010128885450937708, angle_deg: 24.442792253954313, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 25, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.76319918538537435, intercept_m: 0.012490925151446654, angle_deg: 37.350844063520128, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.42996356237091893, intercept_m: 0.0099250767979078437, angle_deg: 23.265942847049185, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.8828975933384029, intercept_m: 0.014064753389333539, angle_deg: 41.441206822606929, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.59413427062574953, intercept_m: 0.010951109623191499, angle_deg: 30.715998140640043, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.2583370446370374, intercept_m: 0.017793024406062393, angle_deg: 51.525846782636918, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 22, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.68783905724869299, intercept_m: 0.011846380687261907, angle_deg: 34.521712402742772, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.0052685499130698, intercept_m: 0.015483744385968921, angle_deg: 45.150535936743822, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.89111782699449338, intercept_m: 0.013833801662241898, angle_deg: 41.704801176290502, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.72246632614660999, intercept_m: 0.012466308966624061, angle_deg: 35.846843581803007, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.95740064190143537, intercept_m: 0.014539987484391149, angle_deg: 43.753255649335536, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.74659084112533869, intercept_m: 0.012622567629050388, angle_deg: 36.744681475862365, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.95740064190143537, intercept_m: 0.014539987484391149, angle_deg: 43.753255649335536, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.7277655547437033, intercept_m: 0.012671091392487305, angle_deg: 36.045837537218212, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.4420877942028034, intercept_m: 0.019590055246158294, angle_deg: 55.261049712811833, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.75369904971860935, intercept_m: 0.013218718099477857, angle_deg: 37.00529854284197, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 6, iterations: 37, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.4545157479646258, intercept_m: 0.019681752876373856, angle_deg: 55.490930719698859, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.52436470360416398, intercept_m: 0.010820119981004296, angle_deg: 27.670930470805914, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 50, converged: false}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.4506890467008167, intercept_m: 0.019572580961471377, angle_deg: 55.420432265742519, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 22, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.67553640852843311, intercept_m: 0.011843626409091144, angle_deg: 34.040458654796964, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.1816428444054581, intercept_m: 0.016886803561280472, angle_deg: 49.759449682286096, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.55375434319148342, intercept_m: 0.010964020232689576, angle_deg: 28.975681996312833, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.1965123003226414, intercept_m: 0.016964358870629026, angle_deg: 50.112390512036725, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.1698450080081053, intercept_m: 0.016620500558039052, angle_deg: 49.475711426713112, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.1800140458933641, intercept_m: 0.016912869218120286, angle_deg: 49.720473314940051, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.0792896831063041, intercept_m: 0.015788038976876414, angle_deg: 47.183805429414875, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.21271086659826, intercept_m: 0.016824739933037684, angle_deg: 50.491047012669185, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.93742186871151401, intercept_m: 0.014473960530145234, angle_deg: 43.150007088463724, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 18, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.2327299027973166, intercept_m: 0.016974475767689842, angle_deg: 50.950769248286868, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.102674065918769, intercept_m: 0.016258118387580751, angle_deg: 47.795545819416191, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.1217303297540424, intercept_m: 0.0164030474554419, angle_deg: 48.283639002973885, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.0854151317584393, intercept_m: 0.016025490297700343, angle_deg: 47.345428770276271, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 22, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.9636587834018101, intercept_m: 0.014413151771999928, angle_deg: 43.939754361198347, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.1903985573600542, intercept_m: 0.016886789426034915, angle_deg: 49.967900517031836, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.9737933753847906, intercept_m: 0.014464560671392518, angle_deg: 44.239312087705812, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.0793392254511818, intercept_m: 0.015772168244575478, angle_deg: 47.185116594572868, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 4, iterations: 11, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.68423246559213191, intercept_m: 0.011594120381133608, angle_deg: 34.381200917140319, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 17, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.2233711208726501, intercept_m: 0.017005903575028718, angle_deg: 50.736974273893871, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.64765748258589106, intercept_m: 0.011191450656644805, angle_deg: 32.929414087985506, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.0870261052168804, intercept_m: 0.01546920743133764, angle_deg: 47.387771556408644, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.75284243278185869, intercept_m: 0.012295129707949307, angle_deg: 36.973985534271584, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 16, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.0767062629051636, intercept_m: 0.015329401677319969, angle_deg: 47.115343974074015, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.79539622262856702, intercept_m: 0.012833786890197225, angle_deg: 38.498607019406492, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 15, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.0549797971097641, intercept_m: 0.015217662714305847, angle_deg: 46.532549879349055, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.86677017141006685, intercept_m: 0.013269611199167834, angle_deg: 40.917769687698026, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.48871434070979541, intercept_m: 0.010442668436919378, angle_deg: 26.04542310459934, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 18, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.88547554131858319, intercept_m: 0.014085819052770334, angle_deg: 41.524104310406678, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 13, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.16508782558188, intercept_m: 0.016500703124455857, angle_deg: 49.360362583485575, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
  profile:
    - [0.00037500000000000001, 0.0094572570900186594]
    - [0.0011250000000000001, 0.0096004933060789902]
    - [0.0018749999999999999, 0.0098269990052987904]
    - [0.0026250000000000002, 0.0098795923271829764]
    - [0.003375, 0.009585450578491703]
    - [0.0041250000000000002, 0.0093051898199134134]
    - [0.004875, 0.0088846969672160513]
    - [0.0056249999999999998, 0.0082349378288868458]
    - [0.0063750000000000005, 0.0075464341664129714]
    - [0.0071250000000000003, 0.0072060901336197091]
    - [0.0078750000000000001, 0.0069665998202418263]
    - [0.0086250000000000007, 0.006350363931512993]
    - [0.0093749999999999997, 0.0057364942628664491]
    - [0.010125, 0.0051399855383321485]
    - [0.010875000000000001, 0.0043678416647470126]
    - [0.011625, 0.0036052247512774189]
    - [0.012375000000000001, 0.0026996228242373451]
    - [0.013125, 0.0022269525079773107]
