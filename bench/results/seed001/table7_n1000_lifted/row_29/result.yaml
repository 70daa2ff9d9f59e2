ok: true
error: ""
angle_deg: 57.708317322306279
angle_std_deg: 5.630629465719351
particles: 1000
simulated_time: 0.73483810300053964
wall_time: 56.680439499000002
steps: 107456
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 57.708317322306279
  angle_of_repose_std_deg: 5.630629465719351
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.64298334012499059
  funnel_outlet_height_m: 0.019366318762078082
  kinetic_energy_per_particle_j: 9.5745715971534056e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.014393501274696676
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011582388741813821
  profile_angle_deg: 56.863839606678859
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.73483810300053964
  steps: 107456
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 56.680439499000002
measurement:
  mean_deg: 57.708317322306279
  std_deg: 5.630629465719351
  profile_angle_deg: 56.863839606678859
  d50_m: 0.0015
  apex_z_m: 0.014393501274696676
  pile_height_m: 0.014393501274696676
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.011393501274696675
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 30
  representative_azimuth_rad: 2.617993877991494
  side_angles_deg: [59.020424582885703, 58.058556554529495, 59.320947323077171, 58.534616193076289, 67.904697666087998, 58.289256116166257, 68.146517391641581, 65.153201523881904, 68.178386000992433, 61.882256973553993, 68.334985381155107, 62.522356842641329, 62.309554726947688, 63.495255233205292, 60.643679071271052, 59.890143039485274, 58.554430740959113, 59.405015585636072, 55.757619829126213, 54.698352876043678, 57.858117689875591, 52.930343002399162, 64.690106404099893, 55.240015546898455, 60.91771695694878, 53.405579226200395, 63.678501518975466, 54.376838750725547, 60.894797540006394, 50.600683326290273, 61.354869056594339, 51.446244412036037, 67.664378783780876, 51.434672303618804, 67.664378783780876, 51.022351919251527, 63.910995211680429, 48.246718826055968, 61.229682734568804, 44.990089103175634, 65.774785700532746, 49.130178641720981, 61.958747759347553, 46.602415539284209, 60.710748022436874, 47.062173881344172, 56.168541806826454, 48.19941581810712, 58.332290848899454, 49.146647703718735, 55.104516573106892, 54.664161810636955, 55.204530644386431, 50.711515615061501, 59.441922686518438, 55.225826277726874, 49.992096945595705, 54.971419887266137, 56.521020428524857, 57.684414480320548, 55.177598808897045, 60.420261924442478, 55.506865710709185, 56.172564513986771, 57.29153331146582, 62.670338708331542, 55.96954544548786, 57.767402125979508, 55.478353655191889, 55.936489719907463, 56.841073052289502, 59.502114408673023]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.6656241335478978, intercept_m: 0.020911253467263663, angle_deg: 59.020424582885703, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 6, iterations: 9, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.6039799233393315, intercept_m: 0.020385211496009442, angle_deg: 58.058556554529495, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 13, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.6855954369136701, intercept_m: 0.02112200846282104, angle_deg: 59.320947323077171, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 9, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.6340668971529717, intercept_m: 0.021026198446315463, angle_deg: 58.534616193076289, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 29, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -2.4632823917032973, intercept_m: 0.026452391474033443, angle_deg: 67.904697666087998, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 5, iterations: 10, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.6184590795221954, intercept_m: 0.020395152512673868, angle_deg: 58.289256116166257, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 6, iterations: 9, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -2.493425791697347, intercept_m: 0.026385878535408691, angle_deg: 68.146517391641581, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -2.1595640590165179, intercept_m: 0.026316074000490342, angle_deg: 65.153201523881904, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 3, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -2.4974456460777033, intercept_m: 0.026404522309442825, angle_deg: 68.178386000992433, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.8714385270806093, intercept_m: 0.021909463185155558, angle_deg: 61.882256973553993, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -2.5173622732672971, intercept_m: 0.026540481514688304, angle_deg: 68.334985381155107, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.9228136075405584, intercept_m: 0.022118058568729025, angle_deg: 62.522356842641329, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 5, iterations: 9, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.9054913309058459, intercept_m: 0.022146485137154778, angle_deg: 62.309554726947688, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -2.0052738309382443, intercept_m: 0.023655290338455558, angle_deg: 63.495255233205292, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.7778818106921237, intercept_m: 0.020878558433245178, angle_deg: 60.643679071271052, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.7244067213500549, intercept_m: 0.020577285888101975, angle_deg: 59.890143039485274, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.6353368680626463, intercept_m: 0.020336295531127192, angle_deg: 58.554430740959113, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.6912455315727735, intercept_m: 0.020287822804210889, angle_deg: 59.405015585636072, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.469116660395948, intercept_m: 0.018950804831328456, angle_deg: 55.757619829126213, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.4122645593685639, intercept_m: 0.018068182618825063, angle_deg: 54.698352876043678, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.5915509925489209, intercept_m: 0.02059614202966082, angle_deg: 57.858117689875591, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.3236934994482819, intercept_m: 0.01720867644648855, angle_deg: 52.930343002399162, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 7, iterations: 28, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -2.1145712299406298, intercept_m: 0.025378213367638246, angle_deg: 64.690106404099893, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 33, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.4409578173178423, intercept_m: 0.018785055625299845, angle_deg: 55.240015546898455, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.7979534832965003, intercept_m: 0.022627493414089973, angle_deg: 60.91771695694878, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.346775102866697, intercept_m: 0.017657698965959708, angle_deg: 53.405579226200395, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 8, iterations: 17, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -2.0214363545137202, intercept_m: 0.025007898434270325, angle_deg: 63.678501518975466, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.3955929772741622, intercept_m: 0.018016703764173372, angle_deg: 54.376838750725547, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.7962615637304713, intercept_m: 0.021764782460272494, angle_deg: 60.894797540006394, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.2174495273756536, intercept_m: 0.017103093081195741, angle_deg: 50.600683326290273, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.8306972272966537, intercept_m: 0.022547030162453168, angle_deg: 61.354869056594339, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.2547541110887341, intercept_m: 0.016824115828990689, angle_deg: 51.446244412036037, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 15, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -2.4339406744223151, intercept_m: 0.02827967147281029, angle_deg: 67.664378783780876, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.2542342860717794, intercept_m: 0.016883131121780501, angle_deg: 51.434672303618804, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -2.4339406744223151, intercept_m: 0.02827967147281029, angle_deg: 67.664378783780876, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.2358826593614192, intercept_m: 0.017047740492402107, angle_deg: 51.022351919251527, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -2.0422458624889526, intercept_m: 0.02410528068173003, angle_deg: 63.910995211680429, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 19, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.1202761939052717, intercept_m: 0.015915098031590139, angle_deg: 48.246718826055968, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.8212275432114737, intercept_m: 0.022793059936464157, angle_deg: 61.229682734568804, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.99965410426600532, intercept_m: 0.015046810781263516, angle_deg: 44.990089103175634, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 17, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -2.2224845687844716, intercept_m: 0.025731636288351335, angle_deg: 65.774785700532746, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 39, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.1556610016593107, intercept_m: 0.016795382275204, angle_deg: 49.130178641720981, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.8774642042040821, intercept_m: 0.023353615147915008, angle_deg: 61.958747759347553, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 23, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.057559657892321, intercept_m: 0.016307088533164364, angle_deg: 46.602415539284209, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 9, iterations: 28, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.7827625694765625, intercept_m: 0.022677909788346835, angle_deg: 60.710748022436874, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.0747044501791108, intercept_m: 0.016649228073729597, angle_deg: 47.062173881344172, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 17, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.4920094304732847, intercept_m: 0.019749902399125205, angle_deg: 56.168541806826454, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 17, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.1184161855654617, intercept_m: 0.016954888284979035, angle_deg: 48.19941581810712, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 8, iterations: 19, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.6211809194156244, intercept_m: 0.02083645192143695, angle_deg: 58.332290848899454, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.156332554420801, intercept_m: 0.017274671614382991, angle_deg: 49.146647703718735, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.4337072195074414, intercept_m: 0.01935944729466485, angle_deg: 55.104516573106892, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 50, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.410479111236598, intercept_m: 0.019829673764155866, angle_deg: 54.664161810636955, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.4390542391633367, intercept_m: 0.019342338080160074, angle_deg: 55.204530644386431, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 50, converged: false}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.2222623743047811, intercept_m: 0.018329218243112337, angle_deg: 50.711515615061501, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.6937348651087514, intercept_m: 0.020846210613566663, angle_deg: 59.441922686518438, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 37, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.4401962303076188, intercept_m: 0.02053197379433697, angle_deg: 55.225826277726874, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.1914198082494885, intercept_m: 0.017411290785863346, angle_deg: 49.992096945595705, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.4266328782547568, intercept_m: 0.020363742112080481, angle_deg: 54.971419887266137, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.5120401761420259, intercept_m: 0.019732742949247706, angle_deg: 56.521020428524857, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 5, iterations: 22, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.5808913179258117, intercept_m: 0.021774736937213445, angle_deg: 57.684414480320548, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.4376117514591433, intercept_m: 0.01875191973718272, angle_deg: 55.177598808897045, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.7617687092197718, intercept_m: 0.023118860110836893, angle_deg: 60.420261924442478, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.4553826077480083, intercept_m: 0.018961418961595616, angle_deg: 55.506865710709185, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.4922359564700642, intercept_m: 0.020814040721840354, angle_deg: 56.172564513986771, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 30, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.557153888071019, intercept_m: 0.01982709399133405, angle_deg: 57.29153331146582, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.9350060067667791, intercept_m: 0.02447772632483905, angle_deg: 62.670338708331542, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.4808624735818361, intercept_m: 0.01912938884598242, angle_deg: 55.96954544548786, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.5859712465824767, intercept_m: 0.021249288241895193, angle_deg: 57.767402125979508, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 25, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.4538320536689315, intercept_m: 0.019013194805203699, angle_deg: 55.478353655191889, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.4790219311126456, intercept_m: 0.019677870908297909, angle_deg: 55.936489719907463, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.5305537253512811, intercept_m: 0.019672574481263142, angle_deg: 56.841073052289502, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.6978063894905531, intercept_m: 0.021731766608022302, angle_deg: 59.502114408673023, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
  profile:
    - [0.00037500000000000001, 0.012895225736921111]
    - [0.0011250000000000001, 0.012832573137961011]
    - [0.0018749999999999999, 0.013300858599514648]
    - [0.0026250000000000002, 0.012707214053865179]
    - [0.003375, 0.012598804740763036]
    - [0.0041250000000000002, 0.011775130297951117]
    - [0.004875, 0.01204653794940435]
    - [0.0056249999999999998, 0.011418298415151176]
    - [0.0063750000000000005, 0.010033914434502597]
    - [0.0071250000000000003, 0.0090944286424938028]
    - [0.0078750000000000001, 0.0080595622119607677]
    - [0.0086250000000000007, 0.0067827999080075892]
    - [0.0093749999999999997, 0.0054521634269295276]
    - [0.010125, 0.0042585092979849429]
    - [0.010875000000000001, 0.0034779996672058217]
    - [0.011625, 0.0021750941818184494]
    - [0.012375000000000001, 0.0024676141725657012]
