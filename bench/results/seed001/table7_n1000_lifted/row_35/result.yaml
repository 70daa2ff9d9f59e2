ok: true
error: ""
angle_deg: 52.651833123046366
angle_std_deg: 6.9216284810772084
particles: 1000
simulated_time: 0.87661393265627841
wall_time: 176.45579650299999
steps: 128188
warnings:
  []
metrics:
  angle_of_repose_deg: 52.651833123046366
  angle_of_repose_std_deg: 6.9216284810772084
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.77876864176710658
  funnel_outlet_height_m: 0.020133937189210097
  kinetic_energy_per_particle_j: 8.5606638015733123e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.013506609812786386
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012072608167479229
  profile_angle_deg: 51.60852533751018
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.87661393265627841
  steps: 128188
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 176.45579650299999
measurement:
  mean_deg: 52.651833123046366
  std_deg: 6.9216284810772084
  profile_angle_deg: 51.60852533751018
  d50_m: 0.0015
  apex_z_m: 0.013506609812786386
  pile_height_m: 0.013506609812786386
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.010506609812786387
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 16
  representative_azimuth_rad: 1.3962634015954636
  side_angles_deg: [44.602432429944834, 56.70303120555878, 16.777924945451524, 58.344309710296614, 48.542095206299642, 54.83864312101452, 48.798467865483964, 55.448155138438445, 48.005848405015655, 60.710622322516201, 49.905994623859456, 60.655770868011437, 54.324452975573749, 55.862483082261903, 51.418081890509221, 52.047701263985374, 53.845645008069404, 51.699100401735151, 54.466381155393385, 51.801955001281648, 60.368994058896142, 51.166728649243375, 60.881842018582908, 48.412522224541249, 58.073739949988251, 51.313812697882064, 56.145622849879324, 56.049928561641593, 56.440507799963804, 52.194122425644018, 56.234295747138781, 51.896027931935038, 55.74554217749693, 49.351556330839784, 51.396455428178832, 53.137965148267888, 49.341639841910172, 52.284972827954704, 50.22324589767269, 52.485726967822295, 44.785927964825198, 56.344366948088066, 42.17170107300398, 61.893655683805321, 40.468610726147027, 57.849666111025343, 40.1831429544375, 53.304582966941766, 38.502333155150446, 53.042678330153564, 41.724774738846349, 53.649370083981431, 41.321456420654897, 53.87353604686124, 46.289224824860497, 55.890614119736007, 53.770128447904831, 54.598041382102799, 56.972586708568507, 60.304860813489498, 56.327818841620974, 63.203745335659647, 54.654036233105955, 61.258005079107662, 58.445652716376088, 57.278871439138946, 54.575086204160634, 56.17061262088189, 55.101304654510777, 58.628265959057806, 54.818138429667279, 51.584841689285184]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.98621768619855488, intercept_m: 0.016564526801800414, angle_deg: 44.602432429944834, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 40, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.5225300351153273, intercept_m: 0.019626254588139061, angle_deg: 56.70303120555878, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.30149744669155848, intercept_m: 0.010378579099091552, angle_deg: 16.777924945451524, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 29, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.6219422669354364, intercept_m: 0.020364906579810254, angle_deg: 58.344309710296614, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.1319691045783309, intercept_m: 0.017423216875030064, angle_deg: 48.542095206299642, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.4196221078057387, intercept_m: 0.018320135980320992, angle_deg: 54.83864312101452, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.142229166740889, intercept_m: 0.017523057141274837, angle_deg: 48.798467865483964, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.4521922304243551, intercept_m: 0.018460364859346785, angle_deg: 55.448155138438445, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.1108405187188966, intercept_m: 0.017180700887503505, angle_deg: 48.005848405015655, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.782753402960531, intercept_m: 0.021443277699940325, angle_deg: 60.710622322516201, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 38, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.1877903824440157, intercept_m: 0.017618526266319028, angle_deg: 49.905994623859456, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.7787602559165936, intercept_m: 0.021379446673658344, angle_deg: 60.655770868011437, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.392901334897654, intercept_m: 0.019440930801775204, angle_deg: 54.324452975573749, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.4749126070235239, intercept_m: 0.018746572445840784, angle_deg: 55.862483082261903, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.2534894955097238, intercept_m: 0.017748246182239719, angle_deg: 51.418081890509221, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.2821404357563921, intercept_m: 0.017339580990791598, angle_deg: 52.047701263985374, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.368613113201294, intercept_m: 0.01890997054471694, angle_deg: 53.845645008069404, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.2661787469953836, intercept_m: 0.01704859823064276, angle_deg: 51.699100401735151, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.4002097131068123, intercept_m: 0.018420884026002671, angle_deg: 54.466381155393385, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.2708625518645962, intercept_m: 0.017020539582616977, angle_deg: 51.801955001281648, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 27, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.7581024101911265, intercept_m: 0.021193855751474117, angle_deg: 60.368994058896142, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.2422712505893538, intercept_m: 0.017135721975119998, angle_deg: 51.166728649243375, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.7953062577431504, intercept_m: 0.021434351868789274, angle_deg: 60.881842018582908, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.126823043801082, intercept_m: 0.016037687310603385, angle_deg: 48.412522224541249, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.6049271060048231, intercept_m: 0.019635278807972393, angle_deg: 58.073739949988251, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.2488209003087205, intercept_m: 0.017016598273065238, angle_deg: 51.313812697882064, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.4907197269445311, intercept_m: 0.019200947257072883, angle_deg: 56.145622849879324, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.4853513569963199, intercept_m: 0.01912932349376276, angle_deg: 56.049928561641593, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 17, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.507432069473202, intercept_m: 0.019005949019208691, angle_deg: 56.440507799963804, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.2889191901783661, intercept_m: 0.017065082408391451, angle_deg: 52.194122425644018, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 20, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.4957181191044193, intercept_m: 0.018828029446659608, angle_deg: 56.234295747138781, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 22, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.2751652065338122, intercept_m: 0.017302752481765455, angle_deg: 51.896027931935038, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 29, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.468451112526119, intercept_m: 0.018688969475233002, angle_deg: 55.74554217749693, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.1647255579860898, intercept_m: 0.016247932565744555, angle_deg: 49.351556330839784, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.2525194337910837, intercept_m: 0.017057611203780888, angle_deg: 51.396455428178832, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 7, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.3337146021143031, intercept_m: 0.01827944362385258, angle_deg: 53.137965148267888, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.1643177732279635, intercept_m: 0.016535139644884653, angle_deg: 49.341639841910172, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.2931477160500944, intercept_m: 0.017845348378693289, angle_deg: 52.284972827954704, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.2012279425239973, intercept_m: 0.016632442658666459, angle_deg: 50.22324589767269, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.3025533896719146, intercept_m: 0.017885313015662548, angle_deg: 52.485726967822295, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 13, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.99255525716610427, intercept_m: 0.015315421506478435, angle_deg: 44.785927964825198, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 21, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.501954996232868, intercept_m: 0.019297934827475816, angle_deg: 56.344366948088066, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 25, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.90584503768638325, intercept_m: 0.014763085862326974, angle_deg: 42.17170107300398, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.8723345673343625, intercept_m: 0.022405878901599067, angle_deg: 61.893655683805321, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.85313365382464079, intercept_m: 0.014378258469186018, angle_deg: 40.468610726147027, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.5910299644341168, intercept_m: 0.020021978363289308, angle_deg: 57.849666111025343, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.84456132733590561, intercept_m: 0.014484797244334279, angle_deg: 40.1831429544375, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 12, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.3418269052651925, intercept_m: 0.018219285310329233, angle_deg: 53.304582966941766, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.79550240513406245, intercept_m: 0.01388304445431526, angle_deg: 38.502333155150446, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 14, iterations: 18, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.3291034991450339, intercept_m: 0.018077265364836947, angle_deg: 53.042678330153564, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.891743449431878, intercept_m: 0.01420088055622535, angle_deg: 41.724774738846349, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 15, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.3588167806568128, intercept_m: 0.017934556826869019, angle_deg: 53.649370083981431, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.87918519729048472, intercept_m: 0.014311165674873845, angle_deg: 41.321456420654897, r_min_m: 0.0041250000000000002, r_max_m: 0.010875000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.3700126442876379, intercept_m: 0.017914303429431296, angle_deg: 53.87353604686124, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.0460463053567257, intercept_m: 0.015797512156523072, angle_deg: 46.289224824860497, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.4764727762767931, intercept_m: 0.01893516652388098, angle_deg: 55.890614119736007, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.3648331450193734, intercept_m: 0.018573445136541987, angle_deg: 53.770128447904831, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 6, iterations: 24, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.4070348318629244, intercept_m: 0.017634531030542137, angle_deg: 54.598041382102799, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 23, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.5382532007276644, intercept_m: 0.020060282545169707, angle_deg: 56.972586708568507, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.7535322820761683, intercept_m: 0.020906191490238736, angle_deg: 60.304860813489498, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.5010150473621502, intercept_m: 0.019823674795001772, angle_deg: 56.327818841620974, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.9799851115309066, intercept_m: 0.023068773771936477, angle_deg: 63.203745335659647, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 23, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.4099509330998277, intercept_m: 0.019251032430238037, angle_deg: 54.654036233105955, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.8233633733367918, intercept_m: 0.021799038247879717, angle_deg: 61.258005079107662, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.6283826142605984, intercept_m: 0.021712770991785944, angle_deg: 58.445652716376088, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 13, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.5563973130546398, intercept_m: 0.020073842485870505, angle_deg: 57.278871439138946, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.4058416883149347, intercept_m: 0.019117627460512987, angle_deg: 54.575086204160634, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.4921260358721689, intercept_m: 0.019289987982721211, angle_deg: 56.17061262088189, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.4335359454397376, intercept_m: 0.019380460631086487, angle_deg: 55.101304654510777, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.640081856258214, intercept_m: 0.021417020631835017, angle_deg: 58.628265959057806, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.4185435474748742, intercept_m: 0.019237552664933967, angle_deg: 54.818138429667279, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.2610005206621309, intercept_m: 0.01846520659158914, angle_deg: 51.584841689285184, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 36, converged: true}
  profile:
    - [0.00037500000000000001, 0.012415318920131785]
    - [0.0011250000000000001, 0.012479603296045923]
    - [0.0018749999999999999, 0.012564854475317723]
    - [0.0026250000000000002, 0.012046464791786095]
    - [0.003375, 0.012046927813311662]
    - [0.0041250000000000002, 0.012123341821044027]
    - [0.004875, 0.011248390429717156]
    - [0.0056249999999999998, 0.010495861454233965]
    - [0.0063750000000000005, 0.0092575515295296954]
    - [0.0071250000000000003, 0.0080192610807945271]
    - [0.0078750000000000001, 0.0078409596287194148]
    - [0.0086250000000000007, 0.0072155803110624684]
    - [0.0093749999999999997, 0.0057916602407785955]
    - [0.010125, 0.0048101671174575443]
    - [0.010875000000000001, 0.0034715772204377895]
    - [0.011625, 0.0023225073366964035]
    - [0.012375000000000001, 0.0022007479143482584]
    - [0.013125, 0.0018417180414346404]
    - [0.013875, 0.0015009294082318986]
