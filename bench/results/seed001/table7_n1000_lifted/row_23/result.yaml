ok: true
error: ""
angle_deg: 50.394167213491997
angle_std_deg: 5.3610652426860721
particles: 1000
simulated_time: 0.61303070005687677
wall_time: 36.651428148999997
steps: 89644
warnings:
  []
metrics:
  angle_of_repose_deg: 50.394167213491997
  angle_of_repose_std_deg: 5.3610652426860721
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.55112857724944153
  funnel_outlet_height_m: 0.019057730403362994
  kinetic_energy_per_particle_j: 6.2992536919082191e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.013377326536209159
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012884752357525484
  profile_angle_deg: 50.573313746398952
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.61303070005687677
  steps: 89644
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 36.651428148999997
measurement:
  mean_deg: 50.394167213491997
  std_deg: 5.3610652426860721
  profile_angle_deg: 50.573313746398952
  d50_m: 0.0015
  apex_z_m: 0.013377326536209159
  pile_height_m: 0.013377326536209159
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.01037732653620916
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 30
  representative_azimuth_rad: 2.617993877991494
  side_angles_deg: [46.510892893495566, 49.621070961033574, 48.089966888420648, 49.503816429702859, 48.333178101370891, 50.717663812223471, 44.336799575024159, 45.885733987531808, 47.662043251850321, 41.950266447610197, 44.858645768249637, 46.877232026238097, 47.020374133179914, 45.87704662623959, 37.494801023773149, 46.606726566420534, 39.880697416206175, 46.731979379590484, 35.280735274358157, 48.300899900197308, 49.681997216159097, 50.162198896174132, 47.259341187797354, 47.172697991122064, 46.12661400295233, 53.883693465907569, 46.931323937115678, 55.382263795809116, 45.512870165469721, 57.230279304434859, 43.034410569980608, 57.238151716238463, 49.202803762980309, 56.812477911207843, 44.801325670680441, 53.126222237239588, 51.6476371046735, 51.498390864921312, 51.993216411159075, 54.047378852471034, 53.881718541153724, 52.787443768288661, 59.386575410960042, 56.177569871028069, 65.324539371317428, 54.705077311954732, 57.137153899030253, 50.386203738222832, 55.003575011163946, 53.529988047011337, 53.976338109814307, 51.213574628820609, 56.814762283871779, 54.246374342519367, 58.069046976082404, 59.361589919919609, 52.976706463781071, 58.236577452473078, 52.168486063532576, 58.774228751623795, 49.02278816233018, 52.169851851103552, 47.34832487205373, 52.266621726260858, 46.39087831126735, 52.780841078499769, 45.217360187593847, 52.373394074737632, 45.749693418431228, 50.394951222837754, 46.725097180818345, 49.496841795709585]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.0541814382905959, intercept_m: 0.015362326017065048, angle_deg: 46.510892893495566, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.1758718932253691, intercept_m: 0.015993704082483302, angle_deg: 49.621070961033574, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.1141256645954256, intercept_m: 0.015574184079153555, angle_deg: 48.089966888420648, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.1710075015817996, intercept_m: 0.015956140916209737, angle_deg: 49.503816429702859, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.1236847797840381, intercept_m: 0.01593401017350244, angle_deg: 48.333178101370891, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.2225300232663052, intercept_m: 0.017036744953399324, angle_deg: 50.717663812223471, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 23, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.97711382404759561, intercept_m: 0.014468784775928587, angle_deg: 44.336799575024159, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 7, iterations: 27, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.0314059544405763, intercept_m: 0.015197038798862236, angle_deg: 45.885733987531808, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.0975241328347198, intercept_m: 0.016378672476465343, angle_deg: 47.662043251850321, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.89883353415536116, intercept_m: 0.014131724639179496, angle_deg: 41.950266447610197, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 19, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.99507793970149883, intercept_m: 0.015269064164720552, angle_deg: 44.858645768249637, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.0677725018178772, intercept_m: 0.015374266526493504, angle_deg: 46.877232026238097, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.0731335234571295, intercept_m: 0.016201560967648694, angle_deg: 47.020374133179914, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.0310930839660175, intercept_m: 0.015046444966419161, angle_deg: 45.87704662623959, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.76718283233393625, intercept_m: 0.014265140684907118, angle_deg: 37.494801023773149, r_min_m: 0.004875, r_max_m: 0.016875000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0577190648599941, intercept_m: 0.015290858409735522, angle_deg: 46.606726566420534, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 18, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.83555752335858691, intercept_m: 0.014702255072297455, angle_deg: 39.880697416206175, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 22, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0623615941050943, intercept_m: 0.015159676359966297, angle_deg: 46.731979379590484, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 22, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.70753479412722475, intercept_m: 0.013584693183166286, angle_deg: 35.280735274358157, r_min_m: 0.004875, r_max_m: 0.016875000000000001, n_points: 10, n_inliers: 9, iterations: 14, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.1224108877127985, intercept_m: 0.015724197395798632, angle_deg: 48.300899900197308, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.1784087160936472, intercept_m: 0.016913403115186507, angle_deg: 49.681997216159097, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.1986283773731792, intercept_m: 0.016843114692587698, angle_deg: 50.162198896174132, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 7, iterations: 20, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.0821477978871803, intercept_m: 0.016037601646205983, angle_deg: 47.259341187797354, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 18, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.0788700869636529, intercept_m: 0.015689429637836871, angle_deg: 47.172697991122064, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 20, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.0401203089181279, intercept_m: 0.015347287884149604, angle_deg: 46.12661400295233, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.3705227923375005, intercept_m: 0.018066961814335848, angle_deg: 53.883693465907569, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 7, iterations: 27, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.0697950069864914, intercept_m: 0.015731977956975819, angle_deg: 46.931323937115678, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.448622933240221, intercept_m: 0.018708756152747405, angle_deg: 55.382263795809116, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 18, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.0180647308666275, intercept_m: 0.015927927129265593, angle_deg: 45.512870165469721, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.5534986491506535, intercept_m: 0.019620749079316525, angle_deg: 57.230279304434859, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.93363854623613118, intercept_m: 0.015597969263182005, angle_deg: 43.034410569980608, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 12, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.5539677429920884, intercept_m: 0.019618560697610511, angle_deg: 57.238151716238463, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 11, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.1586257697127802, intercept_m: 0.01772187538176654, angle_deg: 49.202803762980309, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.528886778506648, intercept_m: 0.01935553139339136, angle_deg: 56.812477911207843, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 10, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.99308889433462655, intercept_m: 0.015777880435422987, angle_deg: 44.801325670680441, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 18, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.3331452369405636, intercept_m: 0.018241437863813291, angle_deg: 53.126222237239588, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.263843190228582, intercept_m: 0.018262518082639859, angle_deg: 51.6476371046735, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.2570998293959992, intercept_m: 0.01765460674028559, angle_deg: 51.498390864921312, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.2796293213078391, intercept_m: 0.018397075333457608, angle_deg: 51.993216411159075, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.3787780992035368, intercept_m: 0.018871799375765941, angle_deg: 54.047378852471034, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 27, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.3704235839477674, intercept_m: 0.018862042489630693, angle_deg: 53.881718541153724, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.3168520023853938, intercept_m: 0.018377867216850353, angle_deg: 52.787443768288661, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.6900037979810174, intercept_m: 0.021140724255070017, angle_deg: 59.386575410960042, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.492517883561727, intercept_m: 0.019691067191317232, angle_deg: 56.177569871028069, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -2.1766110321603298, intercept_m: 0.025253991690921955, angle_deg: 65.324539371317428, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 4, iterations: 12, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.412616061738095, intercept_m: 0.01897614754501346, angle_deg: 54.705077311954732, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.5479647330112485, intercept_m: 0.019688104671995138, angle_deg: 57.137153899030253, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.2081998950891397, intercept_m: 0.017010236131998074, angle_deg: 50.386203738222832, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.4283376820814182, intercept_m: 0.018572762758207902, angle_deg: 55.003575011163946, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.3529027650467438, intercept_m: 0.018571199244211679, angle_deg: 53.529988047011337, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.3751872650267423, intercept_m: 0.018044699098563065, angle_deg: 53.976338109814307, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.2443527586980792, intercept_m: 0.017719795544270289, angle_deg: 51.213574628820609, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.5290198519490374, intercept_m: 0.019258534986683305, angle_deg: 56.814762283871779, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.388902262047949, intercept_m: 0.019263493169780776, angle_deg: 54.246374342519367, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 13, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.6046342591595328, intercept_m: 0.020155381490069835, angle_deg: 58.069046976082404, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 19, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.6883234660842292, intercept_m: 0.021585090221324339, angle_deg: 59.361589919919609, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.3259229258166276, intercept_m: 0.017685256233794081, angle_deg: 52.976706463781071, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.6151362793037831, intercept_m: 0.020465205370816829, angle_deg: 58.236577452473078, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.2877291015484515, intercept_m: 0.017674196850583995, angle_deg: 52.168486063532576, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.6495213720272761, intercept_m: 0.020787479722768905, angle_deg: 58.774228751623795, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.1512928916725773, intercept_m: 0.016266892013465862, angle_deg: 49.02278816233018, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.2877924694117475, intercept_m: 0.017292157380755367, angle_deg: 52.169851851103552, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 21, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.0855252344705044, intercept_m: 0.015816528481894382, angle_deg: 47.34832487205373, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.2922921891165626, intercept_m: 0.01707511647199424, angle_deg: 52.266621726260858, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.0497687450942046, intercept_m: 0.015511376749833883, angle_deg: 46.39087831126735, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 11, iterations: 15, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.3165369762176868, intercept_m: 0.017303090197387357, angle_deg: 52.780841078499769, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.0076162317342776, intercept_m: 0.015026341424544521, angle_deg: 45.217360187593847, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.297279864439685, intercept_m: 0.017268510651003429, angle_deg: 52.373394074737632, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.0265177247362742, intercept_m: 0.015001417396431908, angle_deg: 45.749693418431228, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.2085754998706622, intercept_m: 0.016579206031704038, angle_deg: 50.394951222837754, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 17, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.0621059441600056, intercept_m: 0.015172125412438875, angle_deg: 46.725097180818345, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 8, iterations: 21, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.1707188886396214, intercept_m: 0.016102156826242085, angle_deg: 49.496841795709585, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 17, converged: true}
  profile:
    - [0.00037500000000000001, 0.011999497903927354]
    - [0.0011250000000000001, 0.011554751541576532]
    - [0.0018749999999999999, 0.011834199378282076]
    - [0.0026250000000000002, 0.012122268897101926]
    - [0.003375, 0.011691877382271169]
    - [0.0041250000000000002, 0.01154083523562866]
    - [0.004875, 0.010690973515674841]
    - [0.0056249999999999998, 0.0098444343056515622]
    - [0.0063750000000000005, 0.0090771342898907717]
    - [0.0071250000000000003, 0.008452272074306556]
    - [0.0078750000000000001, 0.0077430121116410545]
    - [0.0086250000000000007, 0.0069189004633351796]
    - [0.0093749999999999997, 0.0058851503497194015]
    - [0.010125, 0.004641005036391959]
    - [0.010875000000000001, 0.0038154655457893769]
    - [0.011625, 0.0024003894768915438]
    - [0.012375000000000001, 0.0019901489980884454]
    - [0.013125, 0.0017812117022895746]
    - [0.013875, 0.0015000506337303945]
