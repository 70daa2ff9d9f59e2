ok: true
error: ""
angle_deg: 48.951224155808205
angle_std_deg: 7.3721181482219089
particles: 1000
simulated_time: 0.44729275834707483
wall_time: 30.126347394
steps: 65408
warnings:
  - "measurement: 1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 3 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 48.951224155808205
  angle_of_repose_std_deg: 7.3721181482219089
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.39537484889609897
  funnel_outlet_height_m: 0.017120984889893328
  kinetic_energy_per_particle_j: 9.690310324099948e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011148991328667349
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011792401960652987
  profile_angle_deg: 45.12035683966721
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 71
  simulated_time_s: 0.44729275834707483
  steps: 65408
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 30.126347394
measurement:
  mean_deg: 48.951224155808205
  std_deg: 7.3721181482219089
  profile_angle_deg: 45.12035683966721
  d50_m: 0.0015
  apex_z_m: 0.011148991328667349
  pile_height_m: 0.011148991328667349
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0081489913286673481
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 71
  n_sides_skipped: 1
  representative_section: 5
  representative_azimuth_rad: 0.43633231299858238
  side_angles_deg: [38.788098727265627, 43.871760954233167, 40.988152445392203, 42.48583114504499, 42.896306047498165, 42.48583114504499, 43.625044818852224, 40.295293961440272, 48.487768008825128, 39.658643130143844, 47.662186363240096, 49.554851812284504, 37.673403805029288, 48.337491134013497, 31.016690632826307, 50.699119215758444, 34.343174844941551, 47.884216043107408, 34.335030398806481, 44.972865198106959, 42.191482493242816, 43.578682294011088, 43.192435060017075, 39.350578647397263, 55.249018972891626, 39.350578647397263, 49.544274376680548, 37.951757409802958, 38.710673522163056, 51.141653518056302, 40.804677327833673, 54.126035759827467, 48.330029104196015, 51.615944651975425, 55.658995061577528, 51.139247824054664, 61.293754684284671, 56.783837367168772, 56.513305424398872, 57.758591274716579, 58.680015707057038, 50.361466923752879, 52.08644732930302, 52.356950313289502, 50.963529375719105, 52.356950313289502, 51.82481764739569, 53.26666485084997, 53.261450734078828, 56.774183341185406, 48.435988800975167, 57.022514368856207, 49.814992371402546, 62.345088328038209, 50.527206526051309, 55.869325875343549, 47.047402849564875, 55.861803452474682, 55.655427124679512, 55.861803452474682, 62.844468006976847, 59.479127333270299, 60.271702517169146, 48.381370436439141, 60.272077838303247, 48.235657474743618, 56.794727526888884, 47.283354031013779, 47.656863599548529, 44.91183924094355, 44.684384117753851]
  warnings:
    - "1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 3 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.80367870520840667, intercept_m: 0.013513963230330233, angle_deg: 38.788098727265627, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 41, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.96137266466860294, intercept_m: 0.014964199402428694, angle_deg: 43.871760954233167, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.86892376984033071, intercept_m: 0.014003264766959997, angle_deg: 40.988152445392203, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 5, iterations: 24, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.91587634102343929, intercept_m: 0.014627871685988987, angle_deg: 42.48583114504499, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 27, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.92913720770523134, intercept_m: 0.014596428607600432, angle_deg: 42.896306047498165, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.91587634102343929, intercept_m: 0.014627871685988987, angle_deg: 42.48583114504499, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 27, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.95312098962268577, intercept_m: 0.014779286835992647, angle_deg: 43.625044818852224, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.84792047399377013, intercept_m: 0.013891506781953443, angle_deg: 40.295293961440272, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.1298082695901255, intercept_m: 0.016378815043738722, angle_deg: 48.487768008825128, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.82899739578665732, intercept_m: 0.013426797044219672, angle_deg: 39.658643130143844, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.0975296393205674, intercept_m: 0.01612036807695658, angle_deg: 47.662186363240096, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.1731218716459491, intercept_m: 0.016952885119881446, angle_deg: 49.554851812284504, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.77214661844658561, intercept_m: 0.013529374674052476, angle_deg: 37.673403805029288, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 28, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.1238551201541902, intercept_m: 0.015774605524403976, angle_deg: 48.337491134013497, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.60125716634473914, intercept_m: 0.011907592691144756, angle_deg: 31.016690632826307, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 20, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.2217229362979534, intercept_m: 0.017225292658135737, angle_deg: 50.699119215758444, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 18, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.6832585097318693, intercept_m: 0.012948848718436285, angle_deg: 34.343174844941551, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.1061092141734405, intercept_m: 0.01625111286778513, angle_deg: 47.884216043107408, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.68305002217462607, intercept_m: 0.012717824546980717, angle_deg: 34.335030398806481, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.99905326502516389, intercept_m: 0.01529662054188821, angle_deg: 44.972865198106959, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 7, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.90647378270522483, intercept_m: 0.014488507231131095, angle_deg: 42.191482493242816, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.95157791067141728, intercept_m: 0.015102814647166707, angle_deg: 43.578682294011088, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.93881407164282882, intercept_m: 0.014734562550874701, angle_deg: 43.192435060017075, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.81996573343991863, intercept_m: 0.014252632410065458, angle_deg: 39.350578647397263, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.4414413441673701, intercept_m: 0.018516730041390917, angle_deg: 55.249018972891626, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 19, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.81996573343991863, intercept_m: 0.014252632410065458, angle_deg: 39.350578647397263, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.1726832910266356, intercept_m: 0.0164320924630929, angle_deg: 49.544274376680548, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.77993056752668233, intercept_m: 0.013684527545507795, angle_deg: 37.951757409802958, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.8014569720439888, intercept_m: 0.013670073086321365, angle_deg: 38.710673522163056, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 22, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.2411588235421718, intercept_m: 0.017682860326163501, angle_deg: 51.141653518056302, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.86331931400456485, intercept_m: 0.013921957766451639, angle_deg: 40.804677327833673, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.3827682508721129, intercept_m: 0.019032671721484651, angle_deg: 54.126035759827467, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.1235604304240021, intercept_m: 0.016934034291210619, angle_deg: 48.330029104196015, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 7, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.2624075295266286, intercept_m: 0.017683002908574757, angle_deg: 51.615944651975425, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 36, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.4636938950125216, intercept_m: 0.020114885318317309, angle_deg: 55.658995061577528, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 4, iterations: 18, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.2410521614531067, intercept_m: 0.017446273848704105, angle_deg: 51.139247824054664, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 35, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.8260648076451378, intercept_m: 0.023481358432461762, angle_deg: 61.293754684284671, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.527219732902326, intercept_m: 0.020486040475226022, angle_deg: 56.783837367168772, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 4, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.5115977632576145, intercept_m: 0.020589506781524814, angle_deg: 56.513305424398872, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.5854308005646633, intercept_m: 0.019799571129710865, angle_deg: 57.758591274716579, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 4, iterations: 18, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.6434195034161363, intercept_m: 0.02182413474750846, angle_deg: 58.680015707057038, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 4, iterations: 14, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.2071384803283547, intercept_m: 0.01708080868823536, angle_deg: 50.361466923752879, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.2839299047097721, intercept_m: 0.016484365175384166, angle_deg: 52.08644732930302, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.2965101545954341, intercept_m: 0.018296046286949749, angle_deg: 52.356950313289502, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.2332911926603274, intercept_m: 0.016060754618440656, angle_deg: 50.963529375719105, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.2965101545954341, intercept_m: 0.018296046286949749, angle_deg: 52.356950313289502, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.2719065773151739, intercept_m: 0.016405669038239749, angle_deg: 51.82481764739569, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.3399751900955921, intercept_m: 0.018832597302957728, angle_deg: 53.26666485084997, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.3397208177652404, intercept_m: 0.017087020465823194, angle_deg: 53.261450734078828, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 50, converged: false}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.526658386125022, intercept_m: 0.020372558371997317, angle_deg: 56.774183341185406, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 20, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.1277530842466448, intercept_m: 0.015395339781091231, angle_deg: 48.435988800975167, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 40, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.5411904722758669, intercept_m: 0.020828762667579319, angle_deg: 57.022514368856207, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 21, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.1839684694695463, intercept_m: 0.016368331261424226, angle_deg: 49.814992371402546, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.9083667113578655, intercept_m: 0.023910960411087825, angle_deg: 62.345088328038209, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.2142713057668881, intercept_m: 0.016509986547293048, angle_deg: 50.527206526051309, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.4752919056221989, intercept_m: 0.020258768833407801, angle_deg: 55.869325875343549, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.0741490409532171, intercept_m: 0.015272343734656456, angle_deg: 47.047402849564875, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.4748749421833423, intercept_m: 0.019943302682557729, angle_deg: 55.861803452474682, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.4634982285510889, intercept_m: 0.01954047869660926, angle_deg: 55.655427124679512, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.4748749421833423, intercept_m: 0.019943302682557729, angle_deg: 55.861803452474682, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.9495097291601666, intercept_m: 0.024866935320437003, angle_deg: 62.844468006976847, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 50, converged: false}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.6962497714559639, intercept_m: 0.021902407664468781, angle_deg: 59.479127333270299, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.7511764547051869, intercept_m: 0.022552258894173345, angle_deg: 60.271702517169146, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.1255897440892413, intercept_m: 0.01641352834741033, angle_deg: 48.381370436439141, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 50, converged: false}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.7512030937625047, intercept_m: 0.022552508739408315, angle_deg: 60.272077838303247, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.119840940879941, intercept_m: 0.016074976335856115, angle_deg: 48.235657474743618, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 19, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.5278533032552177, intercept_m: 0.020069667530827735, angle_deg: 56.794727526888884, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.0830581021696364, intercept_m: 0.015764794862613864, angle_deg: 47.283354031013779, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 23, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.0973248560724453, intercept_m: 0.016310714624714992, angle_deg: 47.656863599548529, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.99692733443860682, intercept_m: 0.015226647613486556, angle_deg: 44.91183924094355, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.98904317262317798, intercept_m: 0.01514702718704075, angle_deg: 44.684384117753851, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 30, converged: true}
  profile:
    - [0.00037500000000000001, 0.0099416319956926943]
    - [0.0011250000000000001, 0.0099202614465007371]
    - [0.0018749999999999999, 0.0098048658140374757]
    - [0.0026250000000000002, 0.0097468731346482106]
    - [0.003375, 0.0099783273583797169]
    - [0.0041250000000000002, 0.010118530068031338]
    - [0.004875, 0.009581302211522728]
    - [0.0056249999999999998, 0.0089955776010701392]
    - [0.0063750000000000005, 0.0088226390579301175]
    - [0.0071250000000000003, 0.0080754779742958256]
    - [0.0078750000000000001, 0.0075274574787421384]
    - [0.0086250000000000007, 0.0065777187768157538]
    - [0.0093749999999999997, 0.0058744154418212905]
    - [0.010125, 0.0052304131106894495]
    - [0.010875000000000001, 0.0043942186847550418]
    - [0.011625, 0.0028649325156012736]
    - [0.012375000000000001, 0.0028263883171538487]
