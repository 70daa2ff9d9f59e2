ok: true
error: ""
angle_deg: 37.784867677328641
angle_std_deg: 4.0167273473153395
particles: 5018
simulated_time: 0.45200219902178879
wall_time: 222.34426162899999
steps: 303970
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 6 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 37.784867677328641
  angle_of_repose_std_deg: 4.0167273473153395
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.3120015179076891
  funnel_outlet_height_m: 0.010703941042277889
  kinetic_energy_per_particle_j: 6.1127684273348779e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.007849642595729938
  pile_radius_m: 0.011194320395396751
  profile_angle_deg: 37.076488171456127
  settle_end_time_s: 0.10400050596927017
  sides_fitted: 66
  simulated_time_s: 0.45200219902178879
  steps: 303970
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 222.34426162899999
measurement:
  mean_deg: 37.784867677328641
  std_deg: 4.0167273473153395
  profile_angle_deg: 37.076488171456127
  d50_m: 0.001
  apex_z_m: 0.007849642595729938
  pile_height_m: 0.007849642595729938
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.005849642595729938
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 66
  n_sides_skipped: 6
  representative_section: 24
  representative_azimuth_rad: 2.0943951023931953
  side_angles_deg: [35.412553202194864, 42.332282747992188, 38.095067113272357, 42.257879204271589, 38.623128675134467, 42.257879204271589, 32.219919635070887, 44.944407967233879, 36.008499529306505, 45.233450049301915, 39.633003737327343, 39.338316394707725, 38.27828512454311, 36.945938327148376, 38.507100429937999, 36.425896160808186, 40.271561829999833, 34.065298760731238, 38.876572987540996, 33.132810098146841, 35.383618857919735, 34.588444848911202, 38.9243246000825, 36.7724627358173, 38.9243246000825, 37.707665051734956, 30.774550515103531, 39.191967727892326, 32.352906150609314, 42.031867051694569, 32.472202130521808, 40.379186603810837, 32.201697117597448, 39.387332556287845, 34.794420834605752, 39.503316334452556, 36.362953152590975, 28.643888506350745, 34.484976708187688, 33.967925697641029, 34.365818016722287, 32.406314580044778, 38.860133995270111, 37.242681271498888, 38.324456474783446, 42.364086811953428, 39.94254170446289, 34.624234094237522, 33.969567608375307, 32.454371287349417, 33.449230198638098, 37.106352209753716, 31.485053992378976, 41.802017885468281, 34.352140390791057, 45.380600296085568, 34.352140390791057, 44.152504935802412, 39.583152228829441, 45.380600296085568, 39.857448169019484, 42.583476054988338, 41.350035326812169, 42.598221348711405, 42.521608907330162, 41.582595266670594]
  warnings:
    - "6 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.71099280745821403, intercept_m: 0.0084697986080291103, angle_deg: 35.412553202194864, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.91096046992419055, intercept_m: 0.010336134251826456, angle_deg: 42.332282747992188, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 22, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.78396113997659211, intercept_m: 0.0091008593027284285, angle_deg: 38.095067113272357, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.90858705849139187, intercept_m: 0.010795141800754384, angle_deg: 42.257879204271589, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.79895064302756436, intercept_m: 0.0092912098606102306, angle_deg: 38.623128675134467, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 26, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.90858705849139187, intercept_m: 0.010795141800754384, angle_deg: 42.257879204271589, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.63021924901389259, intercept_m: 0.0079676682914889968, angle_deg: 32.219919635070887, r_min_m: 0.0035000000000000001, r_max_m: 0.0085000000000000006, n_points: 6, n_inliers: 4, iterations: 14, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.99806135237237403, intercept_m: 0.011133476311060299, angle_deg: 44.944407967233879, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 16, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.72676920308007231, intercept_m: 0.0087341862443716563, angle_deg: 36.008499529306505, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.0081823279438227, intercept_m: 0.01129679534256858, angle_deg: 45.233450049301915, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 17, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.82824265110505413, intercept_m: 0.0092801043667746219, angle_deg: 39.633003737327343, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.81960788675765006, intercept_m: 0.0096069608508400125, angle_deg: 39.338316394707725, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.78913721718385266, intercept_m: 0.0092635129831872224, angle_deg: 38.27828512454311, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.75207575526084314, intercept_m: 0.0089602250281057942, angle_deg: 36.945938327148376, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.79563827266912379, intercept_m: 0.0095309856530983398, angle_deg: 38.507100429937999, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.73796146439582988, intercept_m: 0.0088911067852575233, angle_deg: 36.425896160808186, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.84720872032834338, intercept_m: 0.010039157784836826, angle_deg: 40.271561829999833, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.67616798165598446, intercept_m: 0.008343207224548399, angle_deg: 34.065298760731238, r_min_m: 0.0035000000000000001, r_max_m: 0.0085000000000000006, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.80622340911688328, intercept_m: 0.0097654357331117582, angle_deg: 38.876572987540996, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.65270810036220284, intercept_m: 0.0081737104213583083, angle_deg: 33.132810098146841, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 18, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.71023279797641603, intercept_m: 0.0089488490157167977, angle_deg: 35.383618857919735, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.68955618084559489, intercept_m: 0.0084143917035249278, angle_deg: 34.588444848911202, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 17, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.80759947859410719, intercept_m: 0.0094628576088233423, angle_deg: 38.9243246000825, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.7473462570999454, intercept_m: 0.00893209172429839, angle_deg: 36.7724627358173, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.80759947859410719, intercept_m: 0.0094628576088233423, angle_deg: 38.9243246000825, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.77310154789663288, intercept_m: 0.0090699304958538392, angle_deg: 37.707665051734956, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 16, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.59551778017514423, intercept_m: 0.0076920156638283681, angle_deg: 30.774550515103531, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.81534668585655568, intercept_m: 0.0095188602675332547, angle_deg: 39.191967727892326, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 9, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.63346692508336155, intercept_m: 0.0078678888527532274, angle_deg: 32.352906150609314, r_min_m: 0.0035000000000000001, r_max_m: 0.0085000000000000006, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.90141164839856747, intercept_m: 0.010012811526458653, angle_deg: 42.031867051694569, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.63638839907630806, intercept_m: 0.0079660562011196479, angle_deg: 32.472202130521808, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.85044052396711789, intercept_m: 0.0097217224013123032, angle_deg: 40.379186603810837, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 17, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.62977497600571708, intercept_m: 0.0079317772186202687, angle_deg: 32.201697117597448, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.82103906777244817, intercept_m: 0.0096029521918994977, angle_deg: 39.387332556287845, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.69487370357424871, intercept_m: 0.0085478574370055592, angle_deg: 34.794420834605752, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.82443360328463189, intercept_m: 0.0096213445616410345, angle_deg: 39.503316334452556, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.73626601235815992, intercept_m: 0.0087790537655951482, angle_deg: 36.362953152590975, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.54621181631082072, intercept_m: 0.0075921087528102466, angle_deg: 28.643888506350745, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 6, iterations: 36, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.68689496794374527, intercept_m: 0.0086178931640152143, angle_deg: 34.484976708187688, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 19, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.67369433343040819, intercept_m: 0.0084691214727548331, angle_deg: 33.967925697641029, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.683838359288927, intercept_m: 0.0085142911699061918, angle_deg: 34.365818016722287, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.63477390481410945, intercept_m: 0.0080648423026490057, angle_deg: 32.406314580044778, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.80575011068805358, intercept_m: 0.009369372083569286, angle_deg: 38.860133995270111, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 16, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.76021609224149356, intercept_m: 0.0090801614435779658, angle_deg: 37.242681271498888, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.79044571977353439, intercept_m: 0.0092686544092739007, angle_deg: 38.324456474783446, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 6, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.91197670677560172, intercept_m: 0.010266258382641251, angle_deg: 42.364086811953428, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.83739214568479148, intercept_m: 0.0095506801671293926, angle_deg: 39.94254170446289, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.69047822701439709, intercept_m: 0.0086522347539567668, angle_deg: 34.624234094237522, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.6737359972511141, intercept_m: 0.0087818355361251373, angle_deg: 33.969567608375307, r_min_m: 0.0025000000000000001, r_max_m: 0.010500000000000001, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.63595124296676231, intercept_m: 0.0080937728010429845, angle_deg: 32.454371287349417, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.66061201375372791, intercept_m: 0.008538792626200423, angle_deg: 33.449230198638098, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.75646835538976587, intercept_m: 0.0091272746066904352, angle_deg: 37.106352209753716, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.61244203014700749, intercept_m: 0.0080184505552336107, angle_deg: 31.485053992378976, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.89416656648836046, intercept_m: 0.010075392381120568, angle_deg: 41.802017885468281, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.6834880632405772, intercept_m: 0.0084269729164391065, angle_deg: 34.352140390791057, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0133744964685896, intercept_m: 0.011302838299034695, angle_deg: 45.380600296085568, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.6834880632405772, intercept_m: 0.0084269729164391065, angle_deg: 34.352140390791057, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.97084594967315285, intercept_m: 0.011080229568039548, angle_deg: 44.152504935802412, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.82677677635703528, intercept_m: 0.0091300438805588333, angle_deg: 39.583152228829441, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 38, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.0133744964685896, intercept_m: 0.011302838299034695, angle_deg: 45.380600296085568, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.83486868591875552, intercept_m: 0.0092911727738519672, angle_deg: 39.857448169019484, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.91901502258430501, intercept_m: 0.010646638503851889, angle_deg: 42.583476054988338, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 50, converged: false}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.88006993402089095, intercept_m: 0.0096769875563846117, angle_deg: 41.350035326812169, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.91948984701510061, intercept_m: 0.010778002966040763, angle_deg: 42.598221348711405, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.91702523645450795, intercept_m: 0.010656963268986816, angle_deg: 42.521608907330162, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.88729847194253586, intercept_m: 0.0097650158487853321, angle_deg: 41.582595266670594, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 21, converged: true}
  profile:
    - [0.00050000000000000001, 0.0070861578421749878]
    - [0.0015, 0.0068427310479856522]
    - [0.0025000000000000001, 0.0067391689872350223]
    - [0.0035000000000000001, 0.0060681933515211268]
    - [0.0045000000000000005, 0.0055527551533780745]
    - [0.0054999999999999997, 0.0049809891821338244]
    - [0.0065000000000000006, 0.0043255567196778307]
    - [0.0074999999999999997, 0.0033487471241459496]
    - [0.0085000000000000006, 0.0026016423349807202]
    - [0.0094999999999999998, 0.0018110984373938127]
    - [0.010500000000000001, 0.0011178123938059572]
    - [0.0115, 0.00092421318809251542]
    - [0.012500000000000001, 0.00086009630815962572]
    - [0.0135, 0.00076674112868841142]
