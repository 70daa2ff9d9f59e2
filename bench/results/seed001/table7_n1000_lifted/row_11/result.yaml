ok: true
error: ""
angle_deg: 40.432409476041101
angle_std_deg: 5.8123855755760188
particles: 1000
simulated_time: 0.49521698245566792
wall_time: 96.249365992999998
steps: 72416
warnings:
  []
metrics:
  angle_of_repose_deg: 40.432409476041101
  angle_of_repose_std_deg: 5.8123855755760188
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.44729275834707483
  funnel_outlet_height_m: 0.016454263829869295
  kinetic_energy_per_particle_j: 8.6238330798622563e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.0112858643281706
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.013176139714446878
  profile_angle_deg: 39.490550938031738
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.49521698245566792
  steps: 72416
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 96.249365992999998
measurement:
  mean_deg: 40.432409476041101
  std_deg: 5.8123855755760188
  profile_angle_deg: 39.490550938031738
  d50_m: 0.0015
  apex_z_m: 0.0112858643281706
  pile_height_m: 0.0112858643281706
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0082858643281705988
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 26
  representative_azimuth_rad: 2.2689280275926285
  side_angles_deg: [45.316571982786392, 39.522832807868284, 48.114447977638839, 41.482206414758743, 45.706219021605456, 43.457676126725111, 42.551565098643096, 45.629393253911864, 42.268666655741782, 35.724711356729784, 41.291172902169315, 35.286059058160056, 41.138992446138637, 32.962246033693646, 45.748021183058114, 34.409327073290434, 42.677906891985437, 31.558497982525598, 43.877969369412973, 37.30714951562922, 43.475838394911875, 31.424256081375695, 44.506765408611699, 31.156147169579455, 46.349693302574593, 31.890641773928383, 44.319653109201951, 34.384108353465933, 48.176112126425885, 33.603149065095849, 53.855700983829493, 32.81820070922155, 53.855700983829493, 34.157241102777128, 38.978722093862537, 37.903618423340795, 50.878043044558517, 42.396408367620026, 50.878043044558517, 38.420268851883833, 51.574972611938833, 37.649231302866617, 43.92776493507376, 35.049830534884087, 45.851816827142109, 35.56573029018319, 43.722766991865818, 30.163630123110217, 46.217856765097466, 35.643307273920882, 44.076377009451129, 38.559132422375463, 41.372091374535437, 39.544254784862311, 33.294215499372648, 37.331092035646883, 38.944778250502317, 45.30848233707426, 32.597897288415211, 45.948175167858466, 29.896210030898494, 45.40047135370169, 36.047354205042353, 42.835733255944696, 38.168960544027108, 37.964345671628926, 37.207586389175816, 44.810674572724849, 38.425015492463608, 39.539712618359843, 37.167348375768455, 41.866720395919245]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.0111119559534874, intercept_m: 0.014928477110833579, angle_deg: 45.316571982786392, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.82500591158018022, intercept_m: 0.013040193861009195, angle_deg: 39.522832807868284, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 27, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.1150837633173964, intercept_m: 0.015457580758181532, angle_deg: 48.114447977638839, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 14, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.88417177522899915, intercept_m: 0.013602655035970189, angle_deg: 41.482206414758743, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.0249606191844327, intercept_m: 0.014881114969151378, angle_deg: 45.706219021605456, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.94756164283439459, intercept_m: 0.013965554165835416, angle_deg: 43.457676126725111, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.91798820210914489, intercept_m: 0.014129746999082845, angle_deg: 42.551565098643096, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 14, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.0222148929610086, intercept_m: 0.014605326849663007, angle_deg: 45.629393253911864, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.90893082186805108, intercept_m: 0.014108972632703892, angle_deg: 42.268666655741782, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.71922709052837186, intercept_m: 0.011657270280065258, angle_deg: 35.724711356729784, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 10, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.87824853608857467, intercept_m: 0.013738942555617178, angle_deg: 41.291172902169315, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.7076742358890511, intercept_m: 0.011836490990345361, angle_deg: 35.286059058160056, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.87355475827831131, intercept_m: 0.013907137370979306, angle_deg: 41.138992446138637, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.64847117162844492, intercept_m: 0.011536070248405646, angle_deg: 32.962246033693646, r_min_m: 0.0056249999999999998, r_max_m: 0.015375, n_points: 12, n_inliers: 11, iterations: 14, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.0264577860891293, intercept_m: 0.015771374386148312, angle_deg: 45.748021183058114, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 6, iterations: 20, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.68495342569576123, intercept_m: 0.011998572912890124, angle_deg: 34.409327073290434, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 16, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.92205975708731347, intercept_m: 0.014607076548828216, angle_deg: 42.677906891985437, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.61420605446428433, intercept_m: 0.011193622637489143, angle_deg: 31.558497982525598, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 11, iterations: 11, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.9615811915347684, intercept_m: 0.01532435897812744, angle_deg: 43.877969369412973, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 18, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.76199307151340012, intercept_m: 0.012473407773722134, angle_deg: 37.30714951562922, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 17, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.94816343301518391, intercept_m: 0.01504101049662589, angle_deg: 43.475838394911875, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 6, iterations: 21, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.61098384166968467, intercept_m: 0.011039749947936776, angle_deg: 31.424256081375695, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 11, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.98292939654666533, intercept_m: 0.015332529628470426, angle_deg: 44.506765408611699, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.60457591243611108, intercept_m: 0.011045451413118848, angle_deg: 31.156147169579455, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 12, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.0482589267249949, intercept_m: 0.015799116669437906, angle_deg: 46.349693302574593, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 28, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.62221858997456647, intercept_m: 0.011218245222350116, angle_deg: 31.890641773928383, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 12, iterations: 15, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.97652901166155348, intercept_m: 0.01501652778124199, angle_deg: 44.319653109201951, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 21, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.6843069696981976, intercept_m: 0.011861117941089776, angle_deg: 34.384108353465933, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 10, iterations: 42, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.1175011202809679, intercept_m: 0.015787886958616514, angle_deg: 48.176112126425885, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.66447763737833987, intercept_m: 0.011807932302537428, angle_deg: 33.603149065095849, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 19, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.3691174921411571, intercept_m: 0.018940410641203272, angle_deg: 53.855700983829493, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 21, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.64490570993032104, intercept_m: 0.011673842993706071, angle_deg: 32.81820070922155, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 8, iterations: 39, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.3691174921411571, intercept_m: 0.018940410641203272, angle_deg: 53.855700983829493, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 21, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.67850889256748348, intercept_m: 0.012088190061113507, angle_deg: 34.157241102777128, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 33, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.80916932287824317, intercept_m: 0.013078792765043073, angle_deg: 38.978722093862537, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.77858019144658352, intercept_m: 0.012881873854468548, angle_deg: 37.903618423340795, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.229536710540106, intercept_m: 0.017869720242591178, angle_deg: 50.878043044558517, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.91301053374912888, intercept_m: 0.013753267765900065, angle_deg: 42.396408367620026, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.229536710540106, intercept_m: 0.017869720242591178, angle_deg: 50.878043044558517, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.79316638384413651, intercept_m: 0.012864699482988006, angle_deg: 38.420268851883833, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.2605544744278609, intercept_m: 0.018154629809128318, angle_deg: 51.574972611938833, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 7, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.7714734129019305, intercept_m: 0.01263050273189366, angle_deg: 37.649231302866617, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.96325528763845925, intercept_m: 0.014368184132297663, angle_deg: 43.92776493507376, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.70150444433799153, intercept_m: 0.012062337385252876, angle_deg: 35.049830534884087, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 21, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.0301850011181735, intercept_m: 0.015126989750851142, angle_deg: 45.851816827142109, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 27, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.71502538171194674, intercept_m: 0.012163810256907987, angle_deg: 35.56573029018319, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 18, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.956381277136926, intercept_m: 0.014407346625684374, angle_deg: 43.722766991865818, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 27, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.58116441436734523, intercept_m: 0.010438467572211733, angle_deg: 30.163630123110217, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 12, n_inliers: 11, iterations: 13, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.0434411309358791, intercept_m: 0.015353039535895308, angle_deg: 46.217856765097466, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.71707357405633043, intercept_m: 0.012107753213595241, angle_deg: 35.643307273920882, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.96826825096916247, intercept_m: 0.014936659809794887, angle_deg: 44.076377009451129, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.79712235756522076, intercept_m: 0.012167821624942555, angle_deg: 38.559132422375463, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.88075326937872345, intercept_m: 0.013912115919466721, angle_deg: 41.372091374535437, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.82563446798803608, intercept_m: 0.012569435877296078, angle_deg: 39.544254784862311, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.65673271101821862, intercept_m: 0.011661676954360177, angle_deg: 33.294215499372648, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 8, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.76265379040938175, intercept_m: 0.012101479361627414, angle_deg: 37.331092035646883, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.80818946296207961, intercept_m: 0.01391976290979873, angle_deg: 38.944778250502317, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.010826459554089, intercept_m: 0.014366889364014111, angle_deg: 45.30848233707426, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.63947497277293808, intercept_m: 0.011956253199746037, angle_deg: 32.597897288415211, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 8, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.0336576222384879, intercept_m: 0.014860545091331572, angle_deg: 45.948175167858466, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.57493748771865194, intercept_m: 0.01148387008797877, angle_deg: 29.896210030898494, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.0140777134071357, intercept_m: 0.014725462374436511, angle_deg: 45.40047135370169, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.72780604646200653, intercept_m: 0.012869444030053887, angle_deg: 36.047354205042353, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.92716927352227285, intercept_m: 0.013694693057282728, angle_deg: 42.835733255944696, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.78604556549708327, intercept_m: 0.013026393163398868, angle_deg: 38.168960544027108, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.78028398041648694, intercept_m: 0.012353554282934151, angle_deg: 37.964345671628926, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.75925002723046664, intercept_m: 0.012595696205085383, angle_deg: 37.207586389175816, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.99341303754179955, intercept_m: 0.014823156028269795, angle_deg: 44.810674572724849, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.79330135576868754, intercept_m: 0.012978919494484384, angle_deg: 38.425015492463608, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.82550116086435188, intercept_m: 0.012926989785708829, angle_deg: 39.539712618359843, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 13, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.75814349113986024, intercept_m: 0.012376369259036865, angle_deg: 37.167348375768455, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.89620078432242278, intercept_m: 0.013577775443584532, angle_deg: 41.866720395919245, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
  profile:
    - [0.00037500000000000001, 0.0092978292509241483]
    - [0.0011250000000000001, 0.0091298925380000305]
    - [0.0018749999999999999, 0.0095182200123355362]
    - [0.0026250000000000002, 0.0097256005893632327]
    - [0.003375, 0.0093622420009101866]
    - [0.0041250000000000002, 0.0095778722373842957]
    - [0.004875, 0.0094625078413670977]
    - [0.0056249999999999998, 0.0085561210765330315]
    - [0.0063750000000000005, 0.0082874644930493579]
    - [0.0071250000000000003, 0.0068948928805921414]
    - [0.0078750000000000001, 0.00662798078677947]
    - [0.0086250000000000007, 0.0060271366029335353]
    - [0.0093749999999999997, 0.0056506499395290715]
    - [0.010125, 0.0048477027743352242]
    - [0.010875000000000001, 0.0046966247926923874]
    - [0.011625, 0.0032742732807914047]
    - [0.012375000000000001, 0.0031531345570267907]
    - [0.013125, 0.0020530495169739748]
    - [0.013875, 0.0019450711148204234]
