ok: true
error: ""
angle_deg: 44.417624926235455
angle_std_deg: 4.3871023910902887
particles: 1000
simulated_time: 0.47924224108613689
wall_time: 34.672490625999998
steps: 70080
warnings:
  []
metrics:
  angle_of_repose_deg: 44.417624926235455
  angle_of_repose_std_deg: 4.3871023910902887
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.42333064629277828
  funnel_outlet_height_m: 0.016828888423562977
  kinetic_energy_per_particle_j: 8.8664409233660229e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011808195468543036
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012507034126379634
  profile_angle_deg: 44.606786980816054
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.47924224108613689
  steps: 70080
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 34.672490625999998
measurement:
  mean_deg: 44.417624926235455
  std_deg: 4.3871023910902887
  profile_angle_deg: 44.606786980816054
  d50_m: 0.0015
  apex_z_m: 0.011808195468543036
  pile_height_m: 0.011808195468543036
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0088081954685430355
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 7
  representative_azimuth_rad: 0.6108652381980153
  side_angles_deg: [43.020229341126559, 45.019156010264147, 43.357509777561347, 48.80879738192197, 45.35699128445281, 41.901743266742223, 53.344499211289964, 42.58294377530332, 53.621373342376366, 39.786903288806592, 54.209873556642073, 36.907844239989863, 46.452365413133933, 38.11788769376399, 51.135436425411335, 37.304000610779568, 49.38307911593634, 37.570054716475418, 47.762004417232028, 39.230698071818367, 44.193735135913819, 40.672344892432413, 40.189721325629577, 40.543663542668561, 42.958063558159644, 39.674016374379846, 44.393937315854416, 41.540341947903023, 46.078675924467518, 42.131258028505727, 36.150616020158267, 43.723949315062903, 37.924481537220537, 44.737740280680754, 39.958178961524204, 45.479608933645586, 41.979003175050217, 48.764487147780052, 43.872325457618835, 48.940591344523071, 47.004362460331826, 46.682339521113185, 45.620272479828209, 46.171649677853715, 39.357029351308448, 42.868325475306399, 39.81688933291499, 43.364071281348934, 41.574866428304794, 38.189756319904518, 45.484452629085247, 45.025581984752037, 46.604913339387892, 51.288940529391702, 48.409862639842146, 51.288940529391702, 47.590651239359524, 51.569753692290611, 46.503044484284516, 47.915316738978994, 45.136790962846575, 48.528842458436046, 51.617037814901224, 48.229150566835763, 46.148182552380653, 47.094758669755272, 41.3684897708535, 45.722712325900567, 37.873030796407917, 40.41959024851694, 42.936399073400807, 41.882858153530258]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.93317539512339309, intercept_m: 0.014366084880356875, angle_deg: 43.020229341126559, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.000668894561398, intercept_m: 0.015134302087263843, angle_deg: 45.019156010264147, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.94424920315639305, intercept_m: 0.014586467066184309, angle_deg: 43.357509777561347, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 15, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.1426447507664546, intercept_m: 0.016572963006003437, angle_deg: 48.80879738192197, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.0125396392939183, intercept_m: 0.01538541021363519, angle_deg: 45.35699128445281, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.89730360582101598, intercept_m: 0.014065806786972499, angle_deg: 41.901743266742223, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.3437797547614725, intercept_m: 0.018411821125830636, angle_deg: 53.344499211289964, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.91899788644144986, intercept_m: 0.014470447175721211, angle_deg: 42.58294377530332, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 23, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.3574268601143604, intercept_m: 0.018708134932640424, angle_deg: 53.621373342376366, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.83278140837086889, intercept_m: 0.013240225889705269, angle_deg: 39.786903288806592, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 18, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.3870379343480146, intercept_m: 0.018978624395625907, angle_deg: 54.209873556642073, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.75103534725344345, intercept_m: 0.012483725661314192, angle_deg: 36.907844239989863, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 10, iterations: 14, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.0520270718711928, intercept_m: 0.015838657424354068, angle_deg: 46.452365413133933, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 27, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.78460442483369797, intercept_m: 0.012979703468722048, angle_deg: 38.11788769376399, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.240883196904597, intercept_m: 0.017608759860308347, angle_deg: 51.135436425411335, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.76190620550118771, intercept_m: 0.012680371677970977, angle_deg: 37.304000610779568, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.1660229272476075, intercept_m: 0.016643780197315137, angle_deg: 49.38307911593634, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.76927140449288467, intercept_m: 0.012640882743345051, angle_deg: 37.570054716475418, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 14, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.1013777030151761, intercept_m: 0.015815290469877716, angle_deg: 47.762004417232028, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 47, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.81647265821932491, intercept_m: 0.0132908181316868, angle_deg: 39.230698071818367, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.97224478562394068, intercept_m: 0.014459985248326597, angle_deg: 44.193735135913819, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.85929627292638588, intercept_m: 0.013698923505490415, angle_deg: 40.672344892432413, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.84475805578894148, intercept_m: 0.013526414661777739, angle_deg: 40.189721325629577, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.85539951344339482, intercept_m: 0.013790904684105302, angle_deg: 40.543663542668561, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.93114761623421938, intercept_m: 0.014053604655821519, angle_deg: 42.958063558159644, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 22, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.82945020528185587, intercept_m: 0.01364188362497745, angle_deg: 39.674016374379846, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.97906508568353023, intercept_m: 0.014345518478523335, angle_deg: 44.393937315854416, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.88598127323459941, intercept_m: 0.014258274434986432, angle_deg: 41.540341947903023, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.0383799861534488, intercept_m: 0.01490808227035322, angle_deg: 46.078675924467518, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.90456079370418041, intercept_m: 0.014445213354889436, angle_deg: 42.131258028505727, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.73056658847774536, intercept_m: 0.011845561721651616, angle_deg: 36.150616020158267, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 18, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.95642078786030982, intercept_m: 0.014735404327149254, angle_deg: 43.723949315062903, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.77916521829140262, intercept_m: 0.012232962871887793, angle_deg: 37.924481537220537, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 19, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.9908870577915283, intercept_m: 0.015071460963117253, angle_deg: 44.737740280680754, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.83785655308428819, intercept_m: 0.012775479596351809, angle_deg: 39.958178961524204, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.0168832297434378, intercept_m: 0.015184714360747604, angle_deg: 45.479608933645586, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.89974069722088656, intercept_m: 0.013660630786627692, angle_deg: 41.979003175050217, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 18, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.1408632384419759, intercept_m: 0.016887836119230313, angle_deg: 48.764487147780052, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 31, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.96139162328694128, intercept_m: 0.014430984514393241, angle_deg: 43.872325457618835, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 20, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.1479622516714028, intercept_m: 0.016967822607131228, angle_deg: 48.940591344523071, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 36, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.0725324209487821, intercept_m: 0.015231903192842995, angle_deg: 47.004362460331826, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.0605191046764546, intercept_m: 0.0155126610051315, angle_deg: 46.682339521113185, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.0218894196168389, intercept_m: 0.014828395191058285, angle_deg: 45.620272479828209, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.041758025801931, intercept_m: 0.015182146676375222, angle_deg: 46.171649677853715, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.82015403336078585, intercept_m: 0.013583516382385138, angle_deg: 39.357029351308448, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 27, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.92822767395629013, intercept_m: 0.014240172944043856, angle_deg: 42.868325475306399, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.83366810996035756, intercept_m: 0.013606435015359263, angle_deg: 39.81688933291499, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.94446585307457609, intercept_m: 0.014571557678085646, angle_deg: 43.364071281348934, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.88705740551770862, intercept_m: 0.014248664563428486, angle_deg: 41.574866428304794, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.78663294585892962, intercept_m: 0.013552468387887146, angle_deg: 38.189756319904518, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.0170552000548825, intercept_m: 0.015226655465402087, angle_deg: 45.484452629085247, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.0008933786701222, intercept_m: 0.015763568130413432, angle_deg: 45.025581984752037, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.0576520148644974, intercept_m: 0.015775440516515329, angle_deg: 46.604913339387892, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.2477103968695602, intercept_m: 0.018319552681830057, angle_deg: 51.288940529391702, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 4, iterations: 16, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.1267176918194022, intercept_m: 0.016593981518304903, angle_deg: 48.409862639842146, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 21, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.2477103968695602, intercept_m: 0.018319552681830057, angle_deg: 51.288940529391702, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 4, iterations: 16, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.0947809454438793, intercept_m: 0.016072713196187874, angle_deg: 47.590651239359524, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.2603186766211711, intercept_m: 0.018151748177611306, angle_deg: 51.569753692290611, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.0538922731474274, intercept_m: 0.015706212346970314, angle_deg: 46.503044484284516, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.1073168642288089, intercept_m: 0.017101264130731028, angle_deg: 47.915316738978994, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 23, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0047863416354395, intercept_m: 0.014990151211089662, angle_deg: 45.136790962846575, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.1314415561841189, intercept_m: 0.016852874649321434, angle_deg: 48.528842458436046, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.2624570161595239, intercept_m: 0.017143365226009451, angle_deg: 51.617037814901224, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 21, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.1195849885195894, intercept_m: 0.01674916904362787, angle_deg: 48.229150566835763, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.0409043122237045, intercept_m: 0.014747891649230327, angle_deg: 46.148182552380653, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.075930767973545, intercept_m: 0.016197374302066542, angle_deg: 47.094758669755272, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 17, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.88064165368099478, intercept_m: 0.013755313480102529, angle_deg: 41.3684897708535, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.0255510681386886, intercept_m: 0.015295623139054838, angle_deg: 45.722712325900567, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.7777230769224136, intercept_m: 0.012669954847134176, angle_deg: 37.873030796407917, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.8516564483537814, intercept_m: 0.013475884968378303, angle_deg: 40.41959024851694, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.93044190742703248, intercept_m: 0.014518414894105174, angle_deg: 42.936399073400807, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.89670878967397227, intercept_m: 0.013946362209542771, angle_deg: 41.882858153530258, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
  profile:
    - [0.00037500000000000001, 0.010746645127269677]
    - [0.0011250000000000001, 0.011009685318763375]
    - [0.0018749999999999999, 0.0107225136494327]
    - [0.0026250000000000002, 0.010654273610268312]
    - [0.003375, 0.010203720200903361]
    - [0.0041250000000000002, 0.010099135232587092]
    - [0.004875, 0.0093919174745646337]
    - [0.0056249999999999998, 0.0091415749441238411]
    - [0.0063750000000000005, 0.0080237090177064166]
    - [0.0071250000000000003, 0.0077598450361220156]
    - [0.0078750000000000001, 0.0074002165014460308]
    - [0.0086250000000000007, 0.0066142375135810954]
    - [0.0093749999999999997, 0.0057211289288969158]
    - [0.010125, 0.0052032261596570211]
    - [0.010875000000000001, 0.0042383386796602356]
    - [0.011625, 0.0034210290416186273]
    - [0.012375000000000001, 0.0026324898940516821]
    - [0.013125, 0.0019684874835120218]
