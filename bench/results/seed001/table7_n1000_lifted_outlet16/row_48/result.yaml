ok: true
error: ""
angle_deg: 36.752327190319193
angle_std_deg: 11.832531760640967
particles: 1000
simulated_time: 0.52117593718132771
wall_time: 37.406716336999999
steps: 76212
warnings:
  - "measurement: 1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 2 fitted sides have a surface that rises away from the axis: check the axis"
metrics:
  angle_of_repose_deg: 36.752327190319193
  angle_of_repose_std_deg: 11.832531760640967
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.3454537821163145
  funnel_outlet_height_m: 0.018580108828510286
  kinetic_energy_per_particle_j: 6.1077825728529749e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011312044737856934
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.014872002640153823
  profile_angle_deg: 32.636952824152829
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 71
  simulated_time_s: 0.52117593718132771
  steps: 76212
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 37.406716336999999
measurement:
  mean_deg: 36.752327190319193
  std_deg: 11.832531760640967
  profile_angle_deg: 32.636952824152829
  d50_m: 0.0015
  apex_z_m: 0.011312044737856934
  pile_height_m: 0.011312044737856934
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0083120447378569329
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 71
  n_sides_skipped: 1
  representative_section: 18
  representative_azimuth_rad: 1.5707963267948966
  side_angles_deg: [34.928943554353339, 35.983297994722911, 33.330045254644844, 37.238337818680009, 29.407689455884043, 34.039694085802132, 32.701429563339374, 29.502292641660802, 34.25038192398268, 27.323190189096746, 45.917275459653347, 24.315287977783822, 55.339991769440289, 22.522910381849297, 60.9858777933647, 23.302620339660287, 62.471613949615602, 23.039263564006781, 64.897437739483067, 24.483503128348875, 47.021437627570904, 28.20913228202101, 43.821215305918535, 28.332922185767419, 38.182373284313023, 28.190995798949924, 29.413126256588878, 22.256100041188382, 42.4846308889162, 26.803192936273813, 34.977799668925741, 34.04544489686495, 34.978049032361682, 31.872215304786405, 46.450076949590468, 0.1462743253793774, 59.176498048409258, 14.043715195298979, 41.202210799133013, 43.266846097834929, 34.075459492315403, 38.590594386522426, 29.17629021578146, 60.001538236009239, 30.18760362339329, 30.063946276656704, 57.224851031331042, 30.563164770181526, 62.668035284373154, 41.917595342025869, 54.712088795996742, 35.803053690793966, 46.057347888558873, 38.302846529511065, 44.589890162473388, 37.888191622479333, 41.725453857003153, 37.663196417517639, 18.596659389230069, 43.168925040720751, 31.193966244039121, 43.928333957030837, 38.046793831989852, 36.896232867892969, 34.072077262625925, 35.119881592390698, 32.926852829936522, 34.173789728573048, 32.507190433017612, 35.564909357828242, 31.153128842996729]
  warnings:
    - "1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - "2 fitted sides have a surface that rises away from the axis: check the axis"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.69836092871722488, intercept_m: 0.012542723839807464, angle_deg: 34.928943554353339, r_min_m: 0.004875, r_max_m: 0.016125, n_points: 16, n_inliers: 15, iterations: 16, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.72609724231650452, intercept_m: 0.011498941271659336, angle_deg: 35.983297994722911, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.65762813697854972, intercept_m: 0.012326175761317441, angle_deg: 33.330045254644844, r_min_m: 0.0056249999999999998, r_max_m: 0.015375, n_points: 14, n_inliers: 13, iterations: 16, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.76009648023624155, intercept_m: 0.01166599734606563, angle_deg: 37.238337818680009, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.56364787175983622, intercept_m: 0.011477680342040799, angle_deg: 29.407689455884043, r_min_m: 0.0056249999999999998, r_max_m: 0.016125, n_points: 15, n_inliers: 15, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.67551697481797468, intercept_m: 0.010523409453996537, angle_deg: 34.039694085802132, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 12, n_inliers: 10, iterations: 20, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.64202382464670193, intercept_m: 0.01238683552249544, angle_deg: 32.701429563339374, r_min_m: 0.0063750000000000005, r_max_m: 0.016125, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.56582560201065712, intercept_m: 0.0099631938264081212, angle_deg: 29.502292641660802, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 12, iterations: 25, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.68088552099941457, intercept_m: 0.012908815209510538, angle_deg: 34.25038192398268, r_min_m: 0.0071250000000000003, r_max_m: 0.016125, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.51665116352382578, intercept_m: 0.0098509511424441591, angle_deg: 27.323190189096746, r_min_m: 0.003375, r_max_m: 0.016125, n_points: 18, n_inliers: 18, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.032542726178449, intercept_m: 0.016376719484390713, angle_deg: 45.917275459653347, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 21, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.45183857450724524, intercept_m: 0.00923613455644051, angle_deg: 24.315287977783822, r_min_m: 0.0026250000000000002, r_max_m: 0.016125, n_points: 19, n_inliers: 19, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.4463393372240445, intercept_m: 0.020767938801012339, angle_deg: 55.339991769440289, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 4, iterations: 19, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.41468210700213765, intercept_m: 0.0090494376285728748, angle_deg: 22.522910381849297, r_min_m: 0.0018749999999999999, r_max_m: 0.016125, n_points: 20, n_inliers: 20, iterations: 11, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.8029995546579549, intercept_m: 0.023311745811289437, angle_deg: 60.9858777933647, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 21, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.43072225668679859, intercept_m: 0.0092370432444970289, angle_deg: 23.302620339660287, r_min_m: 0.0018749999999999999, r_max_m: 0.016875000000000001, n_points: 21, n_inliers: 21, iterations: 13, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.9186606838570073, intercept_m: 0.024157206701825609, angle_deg: 62.471613949615602, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.42528380282476508, intercept_m: 0.0090862310706714498, angle_deg: 23.039263564006781, r_min_m: 0.0018749999999999999, r_max_m: 0.016875000000000001, n_points: 21, n_inliers: 20, iterations: 15, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -2.1345229123073532, intercept_m: 0.026448043887785606, angle_deg: 64.897437739483067, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.45537857836110673, intercept_m: 0.0092153227838945567, angle_deg: 24.483503128348875, r_min_m: 0.003375, r_max_m: 0.015375, n_points: 17, n_inliers: 17, iterations: 13, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.0731734614190267, intercept_m: 0.015822845350427092, angle_deg: 47.021437627570904, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.536400526411831, intercept_m: 0.010074763424624968, angle_deg: 28.20913228202101, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.95967656359514542, intercept_m: 0.014709005586053979, angle_deg: 43.821215305918535, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 6, iterations: 22, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.53918594311804924, intercept_m: 0.010109146315194115, angle_deg: 28.332922185767419, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 13, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.78642437232549001, intercept_m: 0.01326515484845173, angle_deg: 38.182373284313023, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 9, iterations: 16, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.5359929772284765, intercept_m: 0.01028591517902964, angle_deg: 28.190995798949924, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.56377291499522286, intercept_m: 0.010610746940594549, angle_deg: 29.413126256588878, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 10, iterations: 25, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.40923509200199082, intercept_m: 0.0088147462626386505, angle_deg: 22.256100041188382, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 11, n_inliers: 10, iterations: 28, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.91583782118797552, intercept_m: 0.015245272332417325, angle_deg: 42.4846308889162, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 8, iterations: 19, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.50520629682691076, intercept_m: 0.010021536473503838, angle_deg: 26.803192936273813, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 11, n_inliers: 10, iterations: 29, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.69963025358629882, intercept_m: 0.012379612733186704, angle_deg: 34.977799668925741, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 9, iterations: 50, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.67566315674369226, intercept_m: 0.012182006710862952, angle_deg: 34.04544489686495, r_min_m: 0.0063750000000000005, r_max_m: 0.015375, n_points: 12, n_inliers: 12, iterations: 22, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.69963673615108868, intercept_m: 0.012379692345478647, angle_deg: 34.978049032361682, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 9, iterations: 50, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.62177256630490985, intercept_m: 0.011578214984712232, angle_deg: 31.872215304786405, r_min_m: 0.0063750000000000005, r_max_m: 0.015375, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.0519429287961084, intercept_m: 0.016235607238233592, angle_deg: 46.450076949590468, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: 0.0025529741354688301, intercept_m: 0.0040853525281424477, angle_deg: 0.1462743253793774, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.675952206901665, intercept_m: 0.022751894073306737, angle_deg: 59.176498048409258, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 7, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: 0.25013856115177313, intercept_m: 0.0012280008749971836, angle_deg: 14.043715195298979, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.8755019824452418, intercept_m: 0.014618208248890948, angle_deg: 41.202210799133013, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.94126042651359731, intercept_m: 0.012724262058390556, angle_deg: 43.266846097834929, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.6764264304611316, intercept_m: 0.012887127300518398, angle_deg: 34.075459492315403, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 24, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.79802077557693285, intercept_m: 0.011286865158025928, angle_deg: 38.590594386522426, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 36, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.55833816738516295, intercept_m: 0.011468710298381474, angle_deg: 29.17629021578146, r_min_m: 0.0063750000000000005, r_max_m: 0.016875000000000001, n_points: 15, n_inliers: 15, iterations: 12, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.7321582016949575, intercept_m: 0.018808429710938667, angle_deg: 60.001538236009239, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.58172428810317867, intercept_m: 0.011782823803507465, angle_deg: 30.18760362339329, r_min_m: 0.0063750000000000005, r_max_m: 0.016875000000000001, n_points: 15, n_inliers: 13, iterations: 17, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.57883932673398941, intercept_m: 0.01155628363209275, angle_deg: 30.063946276656704, r_min_m: 0.0056249999999999998, r_max_m: 0.016875000000000001, n_points: 16, n_inliers: 15, iterations: 12, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.5531753109698283, intercept_m: 0.017827404070839062, angle_deg: 57.224851031331042, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 5, n_inliers: 4, iterations: 18, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.59053093085623121, intercept_m: 0.011294327803095423, angle_deg: 30.563164770181526, r_min_m: 0.0056249999999999998, r_max_m: 0.016125, n_points: 15, n_inliers: 13, iterations: 14, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.9348152917589665, intercept_m: 0.020339539351875449, angle_deg: 62.668035284373154, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 5, n_inliers: 5, iterations: 19, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.89780316338111277, intercept_m: 0.014672400738013803, angle_deg: 41.917595342025869, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 10, iterations: 13, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.4129826929424492, intercept_m: 0.016536126142337799, angle_deg: 54.712088795996742, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.72130376947758645, intercept_m: 0.01220709704339841, angle_deg: 35.803053690793966, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 12, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.0376066743292853, intercept_m: 0.013998396960087499, angle_deg: 46.057347888558873, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.78983308351722159, intercept_m: 0.012895571814552692, angle_deg: 38.302846529511065, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.98578596409090546, intercept_m: 0.013754139920982305, angle_deg: 44.589890162473388, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.77814781865506677, intercept_m: 0.012711855814830298, angle_deg: 37.888191622479333, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.89176472796485695, intercept_m: 0.013655869996425072, angle_deg: 41.725453857003153, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 11, iterations: 21, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.77186228865050044, intercept_m: 0.012745292331469139, angle_deg: 37.663196417517639, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.3364722745620326, intercept_m: 0.0071958711998443966, angle_deg: 18.596659389230069, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 48, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.93804239073662765, intercept_m: 0.013724135417438549, angle_deg: 43.168925040720751, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.60547760233225256, intercept_m: 0.010375318044905772, angle_deg: 31.193966244039121, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 21, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.96327443399793289, intercept_m: 0.013668828400444246, angle_deg: 43.928333957030837, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.78260169651104328, intercept_m: 0.012274019691719637, angle_deg: 38.046793831989852, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 14, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.75071842948468581, intercept_m: 0.011895783090541753, angle_deg: 36.896232867892969, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.67634039303781512, intercept_m: 0.011576021139405862, angle_deg: 34.072077262625925, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 12, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.70333029529436497, intercept_m: 0.011509528243200463, angle_deg: 35.119881592390698, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 13, iterations: 8, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.64759403116452641, intercept_m: 0.011279466971471176, angle_deg: 32.926852829936522, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.67893077225925202, intercept_m: 0.011216363528811514, angle_deg: 34.173789728573048, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.63724670556309781, intercept_m: 0.011134518830694627, angle_deg: 32.507190433017612, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.7150037286234362, intercept_m: 0.011551885468430693, angle_deg: 35.564909357828242, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 11, iterations: 12, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.60450397991251559, intercept_m: 0.010968734723353373, angle_deg: 31.153128842996729, r_min_m: 0.004875, r_max_m: 0.015375, n_points: 15, n_inliers: 15, iterations: 15, converged: true}
  profile:
    - [0.00037500000000000001, 0.0096201523373181837]
    - [0.0011250000000000001, 0.0095095377873662609]
    - [0.0018749999999999999, 0.009546408805798854]
    - [0.0026250000000000002, 0.0098441574894132938]
    - [0.003375, 0.0094020033084343604]
    - [0.0041250000000000002, 0.00948508155651402]
    - [0.004875, 0.0091360439800899345]
    - [0.0056249999999999998, 0.0083161388720913963]
    - [0.0063750000000000005, 0.0079563127311796447]
    - [0.0071250000000000003, 0.006708175685486633]
    - [0.0078750000000000001, 0.0057704180167801964]
    - [0.0086250000000000007, 0.0056447465016308401]
    - [0.0093749999999999997, 0.0049713666691407954]
    - [0.010125, 0.0045583877524745832]
    - [0.010875000000000001, 0.0038399875845575356]
    - [0.011625, 0.003796066581048173]
    - [0.012375000000000001, 0.0034205068790499494]
    - [0.013125, 0.0031034710644415905]
    - [0.013875, 0.0027366485845896345]
    - [0.014625000000000001, 0.0025984718180824627]
    - [0.015375, 0.0022130425249883849]
    - [0.016125, 0.002129497479130822]
