ok: true
error: ""
angle_deg: 37.939918835800285
angle_std_deg: 5.0296502332550483
particles: 1000
simulated_time: 0.45727697170303172
wall_time: 24.587473930000002
steps: 66868
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 37.939918835800285
  angle_of_repose_std_deg: 5.0296502332550483
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.4213338036215869
  funnel_outlet_height_m: 0.015563195319374667
  kinetic_energy_per_particle_j: 7.596652547602393e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.010785454102974532
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012964640135360585
  profile_angle_deg: 36.77647470629217
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.45727697170303172
  steps: 66868
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 24.587473930000002
measurement:
  mean_deg: 37.939918835800285
  std_deg: 5.0296502332550483
  profile_angle_deg: 36.77647470629217
  d50_m: 0.0015
  apex_z_m: 0.010785454102974532
  pile_height_m: 0.010785454102974532
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0077854541029745315
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 1
  representative_azimuth_rad: 0.087266462599716474
  side_angles_deg: [38.146238835633788, 38.341067948322802, 38.214630750995781, 38.033022555609818, 37.356769963377836, 37.420325938704821, 40.563899922841848, 30.241978617924772, 36.525256794974638, 35.699411550637834, 36.271746438051835, 37.348789567583893, 36.376527683934142, 36.971793996677597, 42.770878899039104, 38.623043471119054, 45.579416383301137, 38.8863499465375, 45.057006586663952, 38.731331764858822, 45.628748519653861, 40.49952242045832, 41.856717416374387, 38.170334218011796, 53.895710876192233, 38.46254039825088, 53.811910714674404, 37.874391788978876, 42.420586949131092, 37.748634884556964, 44.228715337100184, 37.253072196707578, 44.714801861305972, 37.507472522423939, 42.041648052569286, 36.017595674947465, 42.530920345378469, 37.559083656512534, 43.053072664613325, 35.364242200780637, 41.811906144711315, 33.596706890199684, 31.492448203939933, 31.02848029804289, 38.511537430784252, 30.912176527737145, 36.475269633944436, 31.929534116137216, 35.767278504782425, 31.129540252085913, 36.583181009773455, 33.488038149397951, 39.472992490149643, 36.96838383735588, 41.583962736929813, 31.272673127973025, 43.055014248664548, 37.270915306135038, 40.212085350295851, 37.646004802130619, 36.901524154415092, 33.573356972848778, 36.283674589274568, 28.261776437718442, 34.151523378483553, 37.552323386173761, 28.354664939838866, 38.831880798841119, 24.265582443101493, 41.661141725752131, 34.780068633676017, 39.04929934091335]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.78540416986108819, intercept_m: 0.012543894091915241, angle_deg: 38.146238835633788, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 23, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.79091689904160489, intercept_m: 0.013219017615503651, angle_deg: 38.341067948322802, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.78733596925583738, intercept_m: 0.012583325611873284, angle_deg: 38.214630750995781, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 21, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.78221420669307551, intercept_m: 0.012728491564754554, angle_deg: 38.033022555609818, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 20, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.76336286789210916, intercept_m: 0.012620192999923559, angle_deg: 37.356769963377836, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 26, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.76512000930202295, intercept_m: 0.012524085472129055, angle_deg: 37.420325938704821, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.85601132290580095, intercept_m: 0.013418881647231049, angle_deg: 40.563899922841848, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.58299516504613957, intercept_m: 0.010909678899944302, angle_deg: 30.241978617924772, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 17, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.74064347637144323, intercept_m: 0.012432419624022389, angle_deg: 36.525256794974638, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.71855732221780955, intercept_m: 0.011760507325823915, angle_deg: 35.699411550637834, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.73381410027443128, intercept_m: 0.012550180634724937, angle_deg: 36.271746438051835, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 9, iterations: 12, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.76314244306685963, intercept_m: 0.01204366891635226, angle_deg: 37.348789567583893, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.73663142792138547, intercept_m: 0.012564675250788684, angle_deg: 36.376527683934142, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.75278250619907283, intercept_m: 0.011543421728597496, angle_deg: 36.971793996677597, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.92506650865777984, intercept_m: 0.014363727335121031, angle_deg: 42.770878899039104, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.79894820669701194, intercept_m: 0.012273226723994017, angle_deg: 38.623043471119054, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.0204327748005577, intercept_m: 0.015289939995588786, angle_deg: 45.579416383301137, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.80650500341554643, intercept_m: 0.01266292654169658, angle_deg: 38.8863499465375, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 18, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.0019918877564631, intercept_m: 0.014976840594234682, angle_deg: 45.057006586663952, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.80204929364412669, intercept_m: 0.012731878464934197, angle_deg: 38.731331764858822, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 19, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.0221918822446128, intercept_m: 0.015144800727411284, angle_deg: 45.628748519653861, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.8540662699883913, intercept_m: 0.013253909943601826, angle_deg: 40.49952242045832, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.89588602624192992, intercept_m: 0.013666643458157718, angle_deg: 41.856717416374387, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 24, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.78608435482115413, intercept_m: 0.012834440126092896, angle_deg: 38.170334218011796, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.3711266771637431, intercept_m: 0.018755506452227649, angle_deg: 53.895710876192233, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.79436901093516288, intercept_m: 0.012920390282472154, angle_deg: 38.46254039825088, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.3669228659345738, intercept_m: 0.018714610057448459, angle_deg: 53.811910714674404, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 40, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.77776119899059493, intercept_m: 0.012824744893032248, angle_deg: 37.874391788978876, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.91378459866832351, intercept_m: 0.013664714173125874, angle_deg: 42.420586949131092, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.77424461891562602, intercept_m: 0.013001982745334813, angle_deg: 37.748634884556964, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 11, iterations: 17, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.97343311060411697, intercept_m: 0.014346575275925874, angle_deg: 44.228715337100184, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 18, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.76050229828075655, intercept_m: 0.012776409769322365, angle_deg: 37.253072196707578, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.99009393399940104, intercept_m: 0.014461053430037589, angle_deg: 44.714801861305972, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.76753421899291385, intercept_m: 0.012396155310842245, angle_deg: 37.507472522423939, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 22, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.9017211164447011, intercept_m: 0.013325961564422019, angle_deg: 42.041648052569286, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.72701184354494097, intercept_m: 0.012235144147300221, angle_deg: 36.017595674947465, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 8, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.91732446111248211, intercept_m: 0.013577999362518011, angle_deg: 42.530920345378469, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 16, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.76896665385237195, intercept_m: 0.012542443182543652, angle_deg: 37.559083656512534, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.93424836625350749, intercept_m: 0.013840022964039104, angle_deg: 43.053072664613325, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 12, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.70972414205580625, intercept_m: 0.012398377016366353, angle_deg: 35.364242200780637, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.89447718280132105, intercept_m: 0.013585572299629381, angle_deg: 41.811906144711315, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.66431556788305868, intercept_m: 0.011936308659674507, angle_deg: 33.596706890199684, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.61261950351444694, intercept_m: 0.011071649129603666, angle_deg: 31.492448203939933, r_min_m: 0.0056249999999999998, r_max_m: 0.015375, n_points: 10, n_inliers: 9, iterations: 13, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.60153735688825938, intercept_m: 0.011248122622745044, angle_deg: 31.02848029804289, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 10, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.79576474354654825, intercept_m: 0.012752219286433608, angle_deg: 38.511537430784252, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.59877633299723276, intercept_m: 0.011150676192795368, angle_deg: 30.912176527737145, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 14, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.73929332823949867, intercept_m: 0.012550561969807762, angle_deg: 36.475269633944436, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.62316058866117441, intercept_m: 0.011495524928529718, angle_deg: 31.929534116137216, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 14, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.72035494232412045, intercept_m: 0.012184851890378328, angle_deg: 35.767278504782425, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.60394197619323198, intercept_m: 0.011075081467766399, angle_deg: 31.129540252085913, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 10, iterations: 20, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.74221018770294267, intercept_m: 0.012583149309936783, angle_deg: 36.583181009773455, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.6615853668142776, intercept_m: 0.011539989531012609, angle_deg: 33.488038149397951, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 7, iterations: 24, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.82354501303059646, intercept_m: 0.013080228039761613, angle_deg: 39.472992490149643, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.75268926383086643, intercept_m: 0.012568293435546975, angle_deg: 36.96838383735588, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 10, iterations: 29, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.88734113004808579, intercept_m: 0.013782986011036773, angle_deg: 41.583962736929813, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.6073564611211284, intercept_m: 0.010724095947425325, angle_deg: 31.272673127973025, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.93431183257890127, intercept_m: 0.014094944245720647, angle_deg: 43.055014248664548, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.76099395036690864, intercept_m: 0.012884102020815595, angle_deg: 37.270915306135038, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 13, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.84542714515631923, intercept_m: 0.012892487116640022, angle_deg: 40.212085350295851, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.77138358782934047, intercept_m: 0.012771452338459385, angle_deg: 37.646004802130619, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 22, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.75086283652065389, intercept_m: 0.01236434959165434, angle_deg: 36.901524154415092, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 50, converged: false}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.66372834342299936, intercept_m: 0.012028886484974572, angle_deg: 33.573356972848778, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 13, iterations: 10, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.73413443911674647, intercept_m: 0.012226854891413117, angle_deg: 36.283674589274568, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 28, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.53758429021122811, intercept_m: 0.010622971981495135, angle_deg: 28.261776437718442, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.67836316713247502, intercept_m: 0.011961514024333019, angle_deg: 34.151523378483553, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.76877891388174968, intercept_m: 0.012372245459582586, angle_deg: 37.552323386173761, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.539675849786451, intercept_m: 0.010639568773784554, angle_deg: 28.354664939838866, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.80493717806965615, intercept_m: 0.012561596678082989, angle_deg: 38.831880798841119, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.45079434602494317, intercept_m: 0.0098733324730570348, angle_deg: 24.265582443101493, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.88975165499388054, intercept_m: 0.013427441233294909, angle_deg: 41.661141725752131, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.69450232455942562, intercept_m: 0.01213596892423714, angle_deg: 34.780068633676017, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.81120969366116213, intercept_m: 0.012680443905840553, angle_deg: 39.04929934091335, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
  profile:
    - [0.00037500000000000001, 0.0089521813236532188]
    - [0.0011250000000000001, 0.0091808203860545678]
    - [0.0018749999999999999, 0.0094239829769766654]
    - [0.0026250000000000002, 0.0096283182500436701]
    - [0.003375, 0.0097226842324058434]
    - [0.0041250000000000002, 0.0092160321887340534]
    - [0.004875, 0.0088659802874034646]
    - [0.0056249999999999998, 0.0082587808114564145]
    - [0.0063750000000000005, 0.0075558354911319792]
    - [0.0071250000000000003, 0.006864603629491265]
    - [0.0078750000000000001, 0.0061229649662265066]
    - [0.0086250000000000007, 0.0058415327411521474]
    - [0.0093749999999999997, 0.0054876023052079399]
    - [0.010125, 0.0050448336726889309]
    - [0.010875000000000001, 0.0042709199718460253]
    - [0.011625, 0.0036157359967327754]
    - [0.012375000000000001, 0.0030508139791702495]
    - [0.013125, 0.0023130998836344866]
    - [0.013875, 0.0018789942523766015]
