ok: true
error: ""
angle_deg: 33.675281454379586
angle_std_deg: 3.7047341177791342
particles: 1000
simulated_time: 0.4872296117709024
wall_time: 21.676008361000001
steps: 71248
warnings:
  []
metrics:
  angle_of_repose_deg: 33.675281454379586
  angle_of_repose_std_deg: 3.7047341177791342
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.42932117430635242
  funnel_outlet_height_m: 0.015869012315575637
  kinetic_energy_per_particle_j: 9.8523534147895067e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011157643028465591
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.014457530890170749
  profile_angle_deg: 32.537290046204781
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.4872296117709024
  steps: 71248
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 21.676008361000001
measurement:
  mean_deg: 33.675281454379586
  std_deg: 3.7047341177791342
  profile_angle_deg: 32.537290046204781
  d50_m: 0.0015
  apex_z_m: 0.011157643028465591
  pile_height_m: 0.011157643028465591
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0081576430284655901
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 3
  representative_azimuth_rad: 0.26179938779914941
  side_angles_deg: [35.654310767915291, 32.750401347340357, 34.054485457750097, 33.043745427458994, 37.379499827317026, 33.253440408129052, 36.909792742993552, 30.597814777017415, 32.74572308640203, 31.304163618336379, 31.744015848258222, 32.671556115539964, 36.884627347344399, 32.119245516750269, 38.067284958502448, 34.874320581427924, 39.465842540938297, 32.77378881199504, 36.416182825109885, 32.84273620397105, 33.471401068824633, 31.138405000763399, 31.95522255443548, 32.666531438362711, 33.102347254579065, 33.051434294157758, 34.970331984953297, 32.747407756122833, 33.747403565169598, 30.629480766211579, 33.340454099971794, 30.880708790996895, 32.770957301440205, 32.003176058406048, 29.87537720371645, 31.492741249253452, 29.755697375991797, 33.008695329699037, 27.67312585147042, 39.988089700319222, 28.117157478835605, 40.744506167564055, 31.714327118229935, 37.224242954419374, 29.241904632838047, 36.389687837270799, 32.88528907425188, 35.538896299036409, 30.222751650944105, 30.296871944551427, 30.312573897619934, 25.170681961904272, 32.202548006352856, 25.1501614954778, 35.114513955795104, 27.692459604190823, 41.128179569910749, 31.108336340586227, 40.695827445348755, 38.550559036638198, 37.674067209174005, 39.888264380364738, 34.380891135170145, 35.378021911689942, 33.029793321125325, 41.951141515148919, 27.390084228202106, 37.769043927678432, 33.097791382902642, 35.189810093959593, 37.692047553018242, 37.855864729785978]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.71736441092677328, intercept_m: 0.012579476240626643, angle_deg: 35.654310767915291, r_min_m: 0.0063750000000000005, r_max_m: 0.015375, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.64323151702920167, intercept_m: 0.010642465068539927, angle_deg: 32.750401347340357, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 7, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.67589300208804104, intercept_m: 0.012064583343761018, angle_deg: 34.054485457750097, r_min_m: 0.0063750000000000005, r_max_m: 0.015375, n_points: 13, n_inliers: 12, iterations: 13, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.65049362539019751, intercept_m: 0.010859353630893308, angle_deg: 33.043745427458994, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.76399094164257286, intercept_m: 0.012891387624115958, angle_deg: 37.379499827317026, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 31, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.65571458983486819, intercept_m: 0.010925514351371636, angle_deg: 33.253440408129052, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.75108853863970004, intercept_m: 0.01269847860670535, angle_deg: 36.909792742993552, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 17, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.59134687391520702, intercept_m: 0.010518472165441321, angle_deg: 30.597814777017415, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.64311608917250018, intercept_m: 0.011712099639803379, angle_deg: 32.74572308640203, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 13, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.60810906734068704, intercept_m: 0.010690264487529317, angle_deg: 31.304163618336379, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 12, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.61867434778882613, intercept_m: 0.011329007034781425, angle_deg: 31.744015848258222, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.64128776680102273, intercept_m: 0.010827829899067835, angle_deg: 32.671556115539964, r_min_m: 0.003375, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 12, iterations: 14, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.75040176776957357, intercept_m: 0.012751643472689572, angle_deg: 36.884627347344399, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 10, iterations: 14, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.62776699074537745, intercept_m: 0.010883432559758278, angle_deg: 32.119245516750269, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 12, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.78317853628775269, intercept_m: 0.012957215865166266, angle_deg: 38.067284958502448, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 10, iterations: 17, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.69694356445727335, intercept_m: 0.011527483492359764, angle_deg: 34.874320581427924, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 9, iterations: 24, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.8233356084187935, intercept_m: 0.013281986395517227, angle_deg: 39.465842540938297, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 15, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.64380874346033234, intercept_m: 0.01108741151279858, angle_deg: 32.77378881199504, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 16, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.73769964377372388, intercept_m: 0.012380375443701172, angle_deg: 36.416182825109885, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 30, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.64551220291850675, intercept_m: 0.011293781407602461, angle_deg: 32.84273620397105, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 9, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.66116798079365824, intercept_m: 0.011755499149339666, angle_deg: 33.471401068824633, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 21, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.60415314812031795, intercept_m: 0.010706387407017997, angle_deg: 31.138405000763399, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.62378321700587558, intercept_m: 0.011399064789067024, angle_deg: 31.95522255443548, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 9, iterations: 20, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.64116401114274091, intercept_m: 0.01109136066857694, angle_deg: 32.666531438362711, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 13, iterations: 21, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.65195017721033399, intercept_m: 0.011536619663480536, angle_deg: 33.102347254579065, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 24, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.65068462207857725, intercept_m: 0.011185302088013035, angle_deg: 33.051434294157758, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.69943613858321185, intercept_m: 0.011931261652977056, angle_deg: 34.970331984953297, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 19, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.64315765403668856, intercept_m: 0.011077428235111221, angle_deg: 32.747407756122833, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 12, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.66811309151371678, intercept_m: 0.011673236180583026, angle_deg: 33.747403565169598, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 13, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.59209305944693102, intercept_m: 0.010617538080117618, angle_deg: 30.629480766211579, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 10, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.65788840379289071, intercept_m: 0.011499901127358596, angle_deg: 33.340454099971794, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 9, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.59803045062176097, intercept_m: 0.010735372092041926, angle_deg: 30.880708790996895, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 13, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.64373884276045945, intercept_m: 0.011519540867108723, angle_deg: 32.770957301440205, r_min_m: 0.0056249999999999998, r_max_m: 0.015375, n_points: 13, n_inliers: 11, iterations: 18, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.62494643159318408, intercept_m: 0.011021179982586001, angle_deg: 32.003176058406048, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 13, iterations: 12, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.57445379780078742, intercept_m: 0.01074821989925186, angle_deg: 29.87537720371645, r_min_m: 0.004875, r_max_m: 0.015375, n_points: 15, n_inliers: 15, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.61262653766712416, intercept_m: 0.011016749017376858, angle_deg: 31.492741249253452, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 12, iterations: 18, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.57167901584449587, intercept_m: 0.010741109164669735, angle_deg: 29.755697375991797, r_min_m: 0.004875, r_max_m: 0.016125, n_points: 16, n_inliers: 16, iterations: 8, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.649623379276833, intercept_m: 0.011281706965590908, angle_deg: 33.008695329699037, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 16, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.52441355668124534, intercept_m: 0.010335138202976655, angle_deg: 27.67312585147042, r_min_m: 0.0041250000000000002, r_max_m: 0.016125, n_points: 15, n_inliers: 15, iterations: 9, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.83874545741587159, intercept_m: 0.013228565752371876, angle_deg: 39.988089700319222, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.53433516472132836, intercept_m: 0.010419919689435052, angle_deg: 28.117157478835605, r_min_m: 0.0041250000000000002, r_max_m: 0.015375, n_points: 15, n_inliers: 15, iterations: 8, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.86148806473185024, intercept_m: 0.013250086065153424, angle_deg: 40.744506167564055, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.61795807906405775, intercept_m: 0.010764389621008848, angle_deg: 31.714327118229935, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 9, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.75970842428837038, intercept_m: 0.012422439768026853, angle_deg: 37.224242954419374, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 22, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.55984131929013514, intercept_m: 0.010308450251557272, angle_deg: 29.241904632838047, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 12, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.73698581054513346, intercept_m: 0.012183844527735611, angle_deg: 36.389687837270799, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 14, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.64656486303151306, intercept_m: 0.011101855441396863, angle_deg: 32.88528907425188, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 10, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.71431783222369727, intercept_m: 0.011948554231205525, angle_deg: 35.538896299036409, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.58254562311939539, intercept_m: 0.010609831751562588, angle_deg: 30.222751650944105, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.58427958394875268, intercept_m: 0.010727777026638345, angle_deg: 30.296871944551427, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 10, iterations: 16, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.58464724978613813, intercept_m: 0.010708873663035951, angle_deg: 30.312573897619934, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 12, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.46993943002747252, intercept_m: 0.0099420547056721618, angle_deg: 25.170681961904272, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 12, iterations: 15, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.62979571708677939, intercept_m: 0.011114242316978433, angle_deg: 32.202548006352856, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.46950225900604819, intercept_m: 0.0098870377397121661, angle_deg: 25.1501614954778, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.70319027912389598, intercept_m: 0.01180260842706472, angle_deg: 35.114513955795104, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 15, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.52484386906965119, intercept_m: 0.010170005077138786, angle_deg: 27.692459604190823, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 13, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.87322208076564534, intercept_m: 0.013561139010968157, angle_deg: 41.128179569910749, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.60343702649670672, intercept_m: 0.011045727449728229, angle_deg: 31.108336340586227, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 9, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.86000899943986808, intercept_m: 0.013373790258175502, angle_deg: 40.695827445348755, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.79687767501030848, intercept_m: 0.012825136355779419, angle_deg: 38.550559036638198, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 15, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.77216510047216969, intercept_m: 0.01244801441177151, angle_deg: 37.674067209174005, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.83578182097282117, intercept_m: 0.013100662448744332, angle_deg: 39.888264380364738, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.68422452762224395, intercept_m: 0.011696759256206918, angle_deg: 34.380891135170145, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 12, iterations: 18, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.71008584765514338, intercept_m: 0.011667321958234644, angle_deg: 35.378021911689942, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 15, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.65014713069604824, intercept_m: 0.011287658462889278, angle_deg: 33.029793321125325, r_min_m: 0.003375, r_max_m: 0.015375, n_points: 16, n_inliers: 15, iterations: 22, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.89886114627342339, intercept_m: 0.013357115922551279, angle_deg: 41.951141515148919, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 19, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.51813122280564061, intercept_m: 0.0096709296999375281, angle_deg: 27.390084228202106, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 10, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.77481450988136014, intercept_m: 0.012421544929111124, angle_deg: 37.769043927678432, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.65183687116060585, intercept_m: 0.010852268243097629, angle_deg: 33.097791382902642, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 9, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.70515608645913763, intercept_m: 0.012067744671529971, angle_deg: 35.189810093959593, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 12, iterations: 14, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.77266614754164564, intercept_m: 0.011628602639143025, angle_deg: 37.692047553018242, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.77724236787090384, intercept_m: 0.012930325953353828, angle_deg: 37.855864729785978, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 19, converged: true}
  profile:
    - [0.00037500000000000001, 0.0091236126743510521]
    - [0.0011250000000000001, 0.0092519285198643456]
    - [0.0018749999999999999, 0.0090518610693567543]
    - [0.0026250000000000002, 0.0093585522615696852]
    - [0.003375, 0.0087369096068813362]
    - [0.0041250000000000002, 0.008485475110181934]
    - [0.004875, 0.0076719027825828696]
    - [0.0056249999999999998, 0.0074450855660594152]
    - [0.0063750000000000005, 0.0072505225529180782]
    - [0.0071250000000000003, 0.0065068213015359198]
    - [0.0078750000000000001, 0.0061762773411451304]
    - [0.0086250000000000007, 0.0058700428867697841]
    - [0.0093749999999999997, 0.0056787747696332427]
    - [0.010125, 0.0045477090331866987]
    - [0.010875000000000001, 0.0043742500154670856]
    - [0.011625, 0.0035781731515349721]
    - [0.012375000000000001, 0.0033242961387717936]
    - [0.013125, 0.002864152344226024]
    - [0.013875, 0.0021539934188915511]
    - [0.014625000000000001, 0.0016481037813950174]
