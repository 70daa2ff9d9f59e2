ok: true
error: ""
angle_deg: 54.84871897344803
angle_std_deg: 4.8908130083102384
particles: 1000
simulated_time: 0.50719803848287459
wall_time: 42.467339572999997
steps: 74168
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 54.84871897344803
  angle_of_repose_std_deg: 4.8908130083102384
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.46925802773017999
  funnel_outlet_height_m: 0.018388317170254645
  kinetic_energy_per_particle_j: 6.298240759669407e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.014414447926165634
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.010572031767752349
  profile_angle_deg: 53.987081560754127
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.50719803848287459
  steps: 74168
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 42.467339572999997
measurement:
  mean_deg: 54.84871897344803
  std_deg: 4.8908130083102384
  profile_angle_deg: 53.987081560754127
  d50_m: 0.0015
  apex_z_m: 0.014414447926165634
  pile_height_m: 0.014414447926165634
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.011414447926165635
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 33
  representative_azimuth_rad: 2.879793265790644
  side_angles_deg: [56.624947117852159, 64.392518098954326, 54.836604901993908, 65.104575528843583, 51.870708697901748, 56.951979812768634, 53.721557199384492, 52.828563739311832, 51.434708409839878, 53.731105230660511, 51.313040136672711, 49.186290639438944, 50.412349164240588, 48.661322136512545, 50.028263652407702, 51.154747323532263, 48.685414959765865, 54.170649405974352, 50.804908938021207, 53.602642353431627, 52.184509830087038, 54.177222207591726, 59.369952718133511, 52.079878766624489, 59.624338567092373, 51.426006611469084, 62.208888089128266, 49.524033105181829, 61.067001858791393, 49.944909671284996, 63.040038050620673, 51.827516024565703, 59.372346277694213, 53.29983007181378, 61.207638498676047, 53.328143344743509, 60.110643928067688, 54.010662441943843, 57.771621302764764, 61.342687207050652, 58.716886927372016, 61.462529282100078, 49.632892353806241, 61.944993331406039, 52.893557116422002, 60.465160838867327, 52.007429939837678, 53.7776551016483, 49.66199176753522, 57.248832192528901, 47.897153356339551, 59.655505728161621, 48.47051372722057, 55.185082649706025, 49.157913511296819, 56.094869647581959, 51.091451864889713, 51.514214491569703, 53.859416731062367, 50.628563381291642, 47.562031657949113, 50.995578722290908, 53.45202818263796, 52.90786848347706, 53.064188619817031, 53.035723911416198, 52.901118658401906, 56.806290010184938, 69.765399150970609, 57.156408505448809, 64.868484502710558, 58.791265721473827]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.5180174111534808, intercept_m: 0.019073074185706775, angle_deg: 56.624947117852159, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -2.086461758818333, intercept_m: 0.024490876937903333, angle_deg: 64.392518098954326, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 12, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.4195148470895771, intercept_m: 0.017838657402045294, angle_deg: 54.836604901993908, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -2.1547661470911628, intercept_m: 0.025893003259086413, angle_deg: 65.104575528843583, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 21, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.2740053996496392, intercept_m: 0.017085023197166874, angle_deg: 51.870708697901748, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.5370431805073368, intercept_m: 0.020942515926986417, angle_deg: 56.951979812768634, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.3624090986075259, intercept_m: 0.017636109051114429, angle_deg: 53.721557199384492, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.3188160641682212, intercept_m: 0.019350820019571738, angle_deg: 52.828563739311832, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.2542359075720584, intercept_m: 0.016942493681707742, angle_deg: 51.434708409839878, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.3628851700487323, intercept_m: 0.019622553333168438, angle_deg: 53.731105230660511, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.2487863885422932, intercept_m: 0.016910770126597047, angle_deg: 51.313040136672711, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.1579508918131336, intercept_m: 0.017527469361077394, angle_deg: 49.186290639438944, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.2093229553583351, intercept_m: 0.01659921715685406, angle_deg: 50.412349164240588, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.1367275954837186, intercept_m: 0.017303811296554568, angle_deg: 48.661322136512545, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.1929482024209432, intercept_m: 0.016217300168892133, angle_deg: 50.028263652407702, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 9, iterations: 23, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.2417395631212955, intercept_m: 0.018196842388146534, angle_deg: 51.154747323532263, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.1376919033091764, intercept_m: 0.015737787641607211, angle_deg: 48.685414959765865, r_min_m: 0.0041250000000000002, r_max_m: 0.010875000000000001, n_points: 10, n_inliers: 9, iterations: 29, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.3850381761696189, intercept_m: 0.019140709345399125, angle_deg: 54.170649405974352, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 24, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.226335643734296, intercept_m: 0.016404587591296271, angle_deg: 50.804908938021207, r_min_m: 0.0041250000000000002, r_max_m: 0.010875000000000001, n_points: 10, n_inliers: 10, iterations: 21, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.3564979742944101, intercept_m: 0.018945544738592383, angle_deg: 53.602642353431627, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.2884727944384149, intercept_m: 0.016473430429742385, angle_deg: 52.184509830087038, r_min_m: 0.0041250000000000002, r_max_m: 0.010125, n_points: 9, n_inliers: 8, iterations: 23, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.3853730116063436, intercept_m: 0.019071675518688085, angle_deg: 54.177222207591726, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 21, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.6888856079697752, intercept_m: 0.019706186623533288, angle_deg: 59.369952718133511, r_min_m: 0.0041250000000000002, r_max_m: 0.010125, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.2836263200386118, intercept_m: 0.01788973089001367, angle_deg: 52.079878766624489, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.7061188104830292, intercept_m: 0.019178017945558228, angle_deg: 59.624338567092373, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 7, iterations: 50, converged: false}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.2538451911783508, intercept_m: 0.017844884043781845, angle_deg: 51.426006611469084, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.8973821501557835, intercept_m: 0.021028813857359073, angle_deg: 62.208888089128266, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.1718445402487145, intercept_m: 0.017406379754912053, angle_deg: 49.524033105181829, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.8090336044849795, intercept_m: 0.020571166701219216, angle_deg: 61.067001858791393, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.1894291409979378, intercept_m: 0.01734833412332153, angle_deg: 49.944909671284996, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.9660056077756671, intercept_m: 0.021362953119365785, angle_deg: 63.040038050620673, r_min_m: 0.0056249999999999998, r_max_m: 0.0093749999999999997, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.2720298689463727, intercept_m: 0.018062394291454977, angle_deg: 51.827516024565703, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.689046552510524, intercept_m: 0.019765903273876399, angle_deg: 59.372346277694213, r_min_m: 0.0056249999999999998, r_max_m: 0.0093749999999999997, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.3415946194164277, intercept_m: 0.018573295482385069, angle_deg: 53.29983007181378, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 24, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.8195678142259395, intercept_m: 0.020643626812950507, angle_deg: 61.207638498676047, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.3429791237249891, intercept_m: 0.01848700330322102, angle_deg: 53.328143344743509, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.7398011436224317, intercept_m: 0.020254787336782945, angle_deg: 60.110643928067688, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.376920696090508, intercept_m: 0.018840450048674427, angle_deg: 54.010662441943843, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.5862301386843329, intercept_m: 0.019526528047345591, angle_deg: 57.771621302764764, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 23, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.8297724102451209, intercept_m: 0.022470359452965553, angle_deg: 61.342687207050652, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.6458035972544272, intercept_m: 0.019804441676101438, angle_deg: 58.716886927372016, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.838901950104272, intercept_m: 0.02253513328173681, angle_deg: 61.462529282100078, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.1763636112773102, intercept_m: 0.015307243196636832, angle_deg: 49.632892353806241, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.8763784525568261, intercept_m: 0.022662392037733143, angle_deg: 61.944993331406039, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.3219280141658976, intercept_m: 0.016733329308239328, angle_deg: 52.893557116422002, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.7649890552897878, intercept_m: 0.021724121551946207, angle_deg: 60.465160838867327, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.2802838091813566, intercept_m: 0.016537087863145873, angle_deg: 52.007429939837678, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.3652092798599698, intercept_m: 0.018692664680165387, angle_deg: 53.7776551016483, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.1775750367968787, intercept_m: 0.016060759058279677, angle_deg: 49.66199176753522, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.5546044814633819, intercept_m: 0.019865173678425135, angle_deg: 57.248832192528901, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 5, iterations: 15, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.1066113979838152, intercept_m: 0.015621612303019151, angle_deg: 47.897153356339551, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.7082481656460908, intercept_m: 0.021554701490512654, angle_deg: 59.655505728161621, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.1291229583857427, intercept_m: 0.01615865187088384, angle_deg: 48.47051372722057, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 18, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.4380123954781405, intercept_m: 0.019443604329259474, angle_deg: 55.185082649706025, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.1567921932151595, intercept_m: 0.016187168569389638, angle_deg: 49.157913511296819, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.487869191637978, intercept_m: 0.020016128685404876, angle_deg: 56.094869647581959, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.2389353169057498, intercept_m: 0.017093242324871319, angle_deg: 51.091451864889713, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.2578126896634836, intercept_m: 0.017947412490894203, angle_deg: 51.514214491569703, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 23, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.3693039247145282, intercept_m: 0.018773016988866617, angle_deg: 53.859416731062367, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.2186580707531691, intercept_m: 0.017528805300153806, angle_deg: 50.628563381291642, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0936833591516737, intercept_m: 0.0169987784896766, angle_deg: 47.562031657949113, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 6, iterations: 24, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.2347023335592597, intercept_m: 0.017856413246741212, angle_deg: 50.995578722290908, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.3490587109276566, intercept_m: 0.018957411589962215, angle_deg: 53.45202818263796, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.3226145111325316, intercept_m: 0.018455492750060871, angle_deg: 52.90786848347706, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.3301426380585499, intercept_m: 0.018736171656905956, angle_deg: 53.064188619817031, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.3287677604839956, intercept_m: 0.018273403435982716, angle_deg: 53.035723911416198, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.3222906746296197, intercept_m: 0.019448204466260645, angle_deg: 52.901118658401906, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.5285263910898632, intercept_m: 0.019600831416804874, angle_deg: 56.806290010184938, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -2.7128637556981201, intercept_m: 0.030261283551712603, angle_deg: 69.765399150970609, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.5491066396671909, intercept_m: 0.01938772316755696, angle_deg: 57.156408505448809, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 21, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -2.1317182326153108, intercept_m: 0.025806951878459081, angle_deg: 64.868484502710558, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.6506283353319895, intercept_m: 0.020080283875808576, angle_deg: 58.791265721473827, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
  profile:
    - [0.00037500000000000001, 0.0135569632218361]
    - [0.0011250000000000001, 0.013251133648001444]
    - [0.0018749999999999999, 0.013328915664193482]
    - [0.0026250000000000002, 0.013209368967720566]
    - [0.003375, 0.013194730196273865]
    - [0.0041250000000000002, 0.013039016023426699]
    - [0.004875, 0.011675072337463168]
    - [0.0056249999999999998, 0.010820161860937707]
    - [0.0063750000000000005, 0.0094576216265372676]
    - [0.0071250000000000003, 0.0081751950669566326]
    - [0.0078750000000000001, 0.0077182460824114629]
    - [0.0086250000000000007, 0.0068425042855821379]
    - [0.0093749999999999997, 0.005233479990622316]
    - [0.010125, 0.0043450139275033658]
    - [0.010875000000000001, 0.0035002737865759211]
