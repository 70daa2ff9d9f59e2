ok: true
error: ""
angle_deg: 47.551460264834304
angle_std_deg: 7.9400634942189701
particles: 1000
simulated_time: 0.45528012903184034
wall_time: 31.675887285000002
steps: 66576
warnings:
  - "measurement: 3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 47.551460264834304
  angle_of_repose_std_deg: 7.9400634942189701
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.40935274759443863
  funnel_outlet_height_m: 0.016846516756738456
  kinetic_energy_per_particle_j: 8.5605024523797708e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011573146371268481
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012071996600824213
  profile_angle_deg: 47.075184004007099
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 69
  simulated_time_s: 0.45528012903184034
  steps: 66576
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 31.675887285000002
measurement:
  mean_deg: 47.551460264834304
  std_deg: 7.9400634942189701
  profile_angle_deg: 47.075184004007099
  d50_m: 0.0015
  apex_z_m: 0.011573146371268481
  pile_height_m: 0.011573146371268481
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0085731463712684815
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 69
  n_sides_skipped: 3
  representative_section: 18
  representative_azimuth_rad: 1.5707963267948966
  side_angles_deg: [52.552494677260391, 48.379072000693036, 54.552523814216435, 51.078640607983516, 54.758373912421398, 54.606164983564739, 54.106233998633328, 54.591046107635776, 53.443719747527197, 54.590920728983647, 58.268447879528267, 53.756581314736323, 58.063424308383581, 52.904476667463321, 53.045496225178361, 48.657179901007964, 42.753820109423259, 58.728585816239551, 45.076038200429302, 55.971682683028106, 45.169240237864457, 55.660178853764926, 49.519298864706663, 58.129325193633214, 56.774263405222854, 48.553852531174527, 59.111095838165333, 57.080524944795734, 59.880991351351859, 52.26221101926653, 50.445380721453262, 40.077818634735145, 51.329697920381349, 45.475137533798453, 48.496735148120784, 38.769135142003705, 51.429032407769633, 38.722247022406719, 50.486993146036674, 36.94815774841237, 48.480388772381801, 39.740983401932091, 46.277381783983117, 32.357357265459711, 46.277381783983117, 31.590292634470988, 45.91464606797355, 32.329890606518518, 46.075406972145039, 31.830849303997262, 43.277731791406538, 37.463618878809207, 44.609777460440441, 29.523511976903666, 41.636770356279257, 35.239511660977193, 46.553658675347442, 36.417396303513556, 45.954296747092961, 36.367712439289747, 43.056572199341552, 37.842538685920651, 55.980537017410242, 42.4708323734678, 55.982913806176185, 44.507071610036689, 55.510592637449292, 42.191598760711365, 51.383294950747505]
  warnings:
    - "3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.3057006131590447, intercept_m: 0.01787157580552191, angle_deg: 52.552494677260391, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 13, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.1254988087895488, intercept_m: 0.016110495866946385, angle_deg: 48.379072000693036, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.4046702697796756, intercept_m: 0.019060655783957846, angle_deg: 54.552523814216435, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 5, iterations: 31, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.2383686601696857, intercept_m: 0.017092489019355735, angle_deg: 51.078640607983516, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 27, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.4154061315568789, intercept_m: 0.019132810869607352, angle_deg: 54.758373912421398, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.4074573954021916, intercept_m: 0.018960239090277765, angle_deg: 54.606164983564739, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.3817623104927326, intercept_m: 0.018234482058886711, angle_deg: 54.106233998633328, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.4066710953293946, intercept_m: 0.019000046292829229, angle_deg: 54.591046107635776, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.3486498698650733, intercept_m: 0.017536736571008217, angle_deg: 53.443719747527197, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.406664577097164, intercept_m: 0.019000289968022357, angle_deg: 54.590920728983647, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 10, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.617145382463713, intercept_m: 0.019583476667429232, angle_deg: 58.268447879528267, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.3641564841952534, intercept_m: 0.018448108697946847, angle_deg: 53.756581314736323, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 10, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.6042834997247268, intercept_m: 0.019082283518418657, angle_deg: 58.063424308383581, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.3224517692900337, intercept_m: 0.017853353571070964, angle_deg: 52.904476667463321, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 5, iterations: 10, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.3292395695795418, intercept_m: 0.018008231483430295, angle_deg: 53.045496225178361, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.1365618966582058, intercept_m: 0.016099969126175579, angle_deg: 48.657179901007964, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.92451414511355157, intercept_m: 0.014262004540337188, angle_deg: 42.753820109423259, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.6465611032723224, intercept_m: 0.020547531699892062, angle_deg: 58.728585816239551, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 27, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.0026577626317348, intercept_m: 0.015241909464086958, angle_deg: 45.076038200429302, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.4809815831825119, intercept_m: 0.019607223548546052, angle_deg: 55.971682683028106, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.0059251175959434, intercept_m: 0.015294523778176247, angle_deg: 45.169240237864457, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.4637588223228208, intercept_m: 0.019413823857300228, angle_deg: 55.660178853764926, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.1716484646433858, intercept_m: 0.016748244966764161, angle_deg: 49.519298864706663, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.6084015544796899, intercept_m: 0.020450939870310825, angle_deg: 58.129325193633214, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.5266630403722634, intercept_m: 0.019608844493021874, angle_deg: 56.774263405222854, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 20, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.13243735639895, intercept_m: 0.016677357201935042, angle_deg: 48.553852531174527, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 4, iterations: 49, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.6716128046682963, intercept_m: 0.020743425506381155, angle_deg: 59.111095838165333, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.5446131907169793, intercept_m: 0.019822069655330208, angle_deg: 57.080524944795734, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 23, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.7237722079741562, intercept_m: 0.02132334930256076, angle_deg: 59.880991351351859, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.2920866678618284, intercept_m: 0.017781006202837023, angle_deg: 52.26221101926653, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.2107435785254581, intercept_m: 0.016147367462292811, angle_deg: 50.445380721453262, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.84141675124455861, intercept_m: 0.013198462132037975, angle_deg: 40.077818634735145, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.249530780913237, intercept_m: 0.016445133424991553, angle_deg: 51.329697920381349, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.016724503638921, intercept_m: 0.01529838910806503, angle_deg: 45.475137533798453, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.1301646135433427, intercept_m: 0.015545111652586194, angle_deg: 48.496735148120784, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 17, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.80313409518703882, intercept_m: 0.013472117450355175, angle_deg: 38.769135142003705, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 17, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.2539810345182598, intercept_m: 0.016721543491065954, angle_deg: 51.429032407769633, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.80178876999943183, intercept_m: 0.013471038968041981, angle_deg: 38.722247022406719, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 38, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.2125360736567843, intercept_m: 0.016574891174866383, angle_deg: 50.486993146036674, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.75213640313079178, intercept_m: 0.012815066933088726, angle_deg: 36.94815774841237, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 22, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.1295151216051997, intercept_m: 0.015738961897874187, angle_deg: 48.480388772381801, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.83142503241339649, intercept_m: 0.013526604607610165, angle_deg: 39.740983401932091, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.0456135250056875, intercept_m: 0.015266641595821242, angle_deg: 46.277381783983117, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.63357579116009588, intercept_m: 0.011774278899009382, angle_deg: 32.357357265459711, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.0456135250056875, intercept_m: 0.015266641595821242, angle_deg: 46.277381783983117, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.61497058005304517, intercept_m: 0.011537318616592573, angle_deg: 31.590292634470988, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 30, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.032447912114616, intercept_m: 0.015070723257900388, angle_deg: 45.91464606797355, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.63290417810691246, intercept_m: 0.011836942319640737, angle_deg: 32.329890606518518, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 24, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.0382614217114257, intercept_m: 0.015177877826077048, angle_deg: 46.075406972145039, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.62077192686940508, intercept_m: 0.011777481877229802, angle_deg: 31.830849303997262, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.94161880852648316, intercept_m: 0.013891117664825765, angle_deg: 43.277731791406538, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.76631864414717243, intercept_m: 0.012743715888348502, angle_deg: 37.463618878809207, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.98647059881124699, intercept_m: 0.014190335244641746, angle_deg: 44.609777460440441, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 13, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.56631462163941393, intercept_m: 0.011248757542157185, angle_deg: 29.523511976903666, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 10, iterations: 27, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.88898984246987278, intercept_m: 0.013388270978887932, angle_deg: 41.636770356279257, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 21, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.70645567596616943, intercept_m: 0.012284251794508235, angle_deg: 35.239511660977193, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.0557585605510067, intercept_m: 0.015063944011468917, angle_deg: 46.553658675347442, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.73773234921157815, intercept_m: 0.012494943921101828, angle_deg: 36.417396303513556, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.033878643184637, intercept_m: 0.015292815311760487, angle_deg: 45.954296747092961, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.73639411404659938, intercept_m: 0.012383584481749732, angle_deg: 36.367712439289747, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.93436276163718579, intercept_m: 0.01512788863518792, angle_deg: 43.056572199341552, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 15, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.77686934703270627, intercept_m: 0.01285458598620255, angle_deg: 37.842538685920651, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.4814751810732729, intercept_m: 0.020066693182753448, angle_deg: 55.980537017410242, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 26, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.91539509138954056, intercept_m: 0.014238594120429021, angle_deg: 42.4708323734678, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 19, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.481607717136723, intercept_m: 0.019938810884951835, angle_deg: 55.982913806176185, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.98293990414705401, intercept_m: 0.014870993975746443, angle_deg: 44.507071610036689, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.4555854529532561, intercept_m: 0.019763119866556021, angle_deg: 55.510592637449292, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.9064774793862862, intercept_m: 0.014250023595583259, angle_deg: 42.191598760711365, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.2519295652707922, intercept_m: 0.017287449599331338, angle_deg: 51.383294950747505, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 5, iterations: 31, converged: true}
  profile:
    - [0.00037500000000000001, 0.011062706869661784]
    - [0.0011250000000000001, 0.010733433378312054]
    - [0.0018749999999999999, 0.010311313095404824]
    - [0.0026250000000000002, 0.010539229009416499]
    - [0.003375, 0.009965708027099781]
    - [0.0041250000000000002, 0.010030115132303802]
    - [0.004875, 0.0098424883865950406]
    - [0.0056249999999999998, 0.0095265310185021282]
    - [0.0063750000000000005, 0.008787832579935019]
    - [0.0071250000000000003, 0.0077506132177456071]
    - [0.0078750000000000001, 0.0072582657725100714]
    - [0.0086250000000000007, 0.0063335060291901365]
    - [0.0093749999999999997, 0.0053656548131840965]
    - [0.010125, 0.0049863557207336685]
    - [0.010875000000000001, 0.003865646474706001]
    - [0.011625, 0.0029565621616358274]
    - [0.012375000000000001, 0.0022732072898206152]
