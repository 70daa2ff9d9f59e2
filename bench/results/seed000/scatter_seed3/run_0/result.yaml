ok: true
error: ""
angle_deg: 35.169234807615339
angle_std_deg: 2.8254797809546566
particles: 4844
simulated_time: 0.50000243254662291
wall_time: 351.11716731199999
steps: 336250
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 28 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 35.169234807615339
  angle_of_repose_std_deg: 2.8254797809546566
  clumps_fjs1_elongated: 256
  clumps_fjs1_flat: 220
  clumps_fjs1_general: 275
  clumps_fjs1_sphere_like: 249
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.30600148871708482
  funnel_outlet_height_m: 0.010831547867814491
  kinetic_energy_per_particle_j: 8.1195126899034835e-12
  particles_in_funnel: 0
  particles_in_pile: 4844
  particles_lost: 0
  pile_height_m: 0.0075831082677869479
  pile_radius_m: 0.010997783501664329
  profile_angle_deg: .nan
  settle_end_time_s: 0.10200049623908741
  sides_fitted: 44
  simulated_time_s: 0.50000243254662291
  steps: 336250
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 351.11716731199999
measurement:
  mean_deg: 35.169234807615339
  std_deg: 2.8254797809546566
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0075831082677869479
  pile_height_m: 0.0075831082677869479
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0055831082677869478
  crop_reduced: false
  n_particles: 4844
  n_particles_above_plate: 4844
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 44
  n_sides_skipped: 28
  representative_section: 13
  representative_azimuth_rad: 1.1344640137963142
  side_angles_deg: [36.370369898547665, 33.598249597476425, 35.656532824775915, 35.706888868423356, 35.545850690400862, 34.558660962352356, 34.87114405198534, 33.762936455075206, 34.992589969023243, 33.68620439210882, 33.131120390032564, 36.061793735748118, 36.139666447052264, 32.650195177570112, 36.139666447052264, 35.538819227106771, 36.552429281898981, 35.863138457003679, 31.238208525701914, 30.547981197623788, 34.227258138038536, 38.043424161799877, 32.561101365817365, 37.247042260553776, 33.656242212758315, 37.146735211251688, 33.737458165019596, 37.914848525984411, 35.745831050565556, 32.92810636258578, 29.881523001225542, 30.10786775728949, 30.880574161980821, 33.554611201020634, 34.57488460365748, 33.017047129550782, 36.527055062357398, 33.171010807391056, 38.365557906564703, 41.280154989991672, 39.386759293071727, 39.386759293071727, 42.910381334244967, 38.581650942322732]
  warnings:
    - "28 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 1 side fits reached opt.max_iterations = 50 without converging
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.73646564944478043, intercept_m: 0.0087354304596862602, angle_deg: 36.370369898547665, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.66435437645148676, intercept_m: 0.0081733209524570329, angle_deg: 33.598249597476425, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.71742315254754785, intercept_m: 0.0085972409759138713, angle_deg: 35.656532824775915, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 25, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.7187552269250802, intercept_m: 0.0083694347731392889, angle_deg: 35.706888868423356, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 50, converged: false}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.71450115776974943, intercept_m: 0.008550643453405473, angle_deg: 35.545850690400862, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 23, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.68878945742042841, intercept_m: 0.0083260540949605943, angle_deg: 34.558660962352356, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.69686119741664387, intercept_m: 0.0085382333125779229, angle_deg: 34.87114405198534, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 25, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.66850527495117162, intercept_m: 0.00821894419607711, angle_deg: 33.762936455075206, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.70001481721531944, intercept_m: 0.0085633887118833109, angle_deg: 34.992589969023243, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 23, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.66656928023606521, intercept_m: 0.0081956456207866544, angle_deg: 33.68620439210882, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.65266604622673774, intercept_m: 0.0080534176461350953, angle_deg: 33.131120390032564, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 6, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.72819162855244879, intercept_m: 0.0087030431149583715, angle_deg: 36.061793735748118, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.73027352469815998, intercept_m: 0.0088691677042085967, angle_deg: 36.139666447052264, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.6407617521496265, intercept_m: 0.0080214905861719452, angle_deg: 32.650195177570112, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 15, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.73027352469815998, intercept_m: 0.0088691677042085967, angle_deg: 36.139666447052264, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.71431580069941714, intercept_m: 0.0086589366551385986, angle_deg: 35.538819227106771, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.74137813463425117, intercept_m: 0.0089595450427174071, angle_deg: 36.552429281898981, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.72289925866984717, intercept_m: 0.0088568568311148156, angle_deg: 35.863138457003679, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 24, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.60653335083737181, intercept_m: 0.0080701182601467438, angle_deg: 31.238208525701914, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 19, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.59017356967971391, intercept_m: 0.0080587140047840566, angle_deg: 30.547981197623788, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.68029499242420832, intercept_m: 0.0085572739854459651, angle_deg: 34.227258138038536, r_min_m: 0.0025000000000000001, r_max_m: 0.0115, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.78250686881825338, intercept_m: 0.0092385043131631393, angle_deg: 38.043424161799877, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 44, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.63857051628184536, intercept_m: 0.0082758695392822559, angle_deg: 32.561101365817365, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.76033620103861188, intercept_m: 0.0092746758500558291, angle_deg: 37.247042260553776, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.66581425537562922, intercept_m: 0.0084131347911963836, angle_deg: 33.656242212758315, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.75757709024008868, intercept_m: 0.0092120202657043002, angle_deg: 37.146735211251688, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.66786205886508299, intercept_m: 0.0084045994486874626, angle_deg: 33.737458165019596, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 21, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.77889505581483098, intercept_m: 0.0093390316742343153, angle_deg: 37.914848525984411, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.71978652351221517, intercept_m: 0.0088773481214543242, angle_deg: 35.745831050565556, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.64762508514312034, intercept_m: 0.0083499600810937186, angle_deg: 32.92810636258578, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.57459646794269226, intercept_m: 0.0077204812156418225, angle_deg: 29.881523001225542, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.57986320027683724, intercept_m: 0.0077408848870904609, angle_deg: 30.10786775728949, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.59802726055194033, intercept_m: 0.0079489894339929024, angle_deg: 30.880574161980821, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.66325713795705998, intercept_m: 0.0083610932845803107, angle_deg: 33.554611201020634, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 22, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.68920703277120898, intercept_m: 0.0085408879945289441, angle_deg: 34.57488460365748, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.64983068027310653, intercept_m: 0.008296306084504896, angle_deg: 33.017047129550782, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.74069207989295127, intercept_m: 0.0086544059843797344, angle_deg: 36.527055062357398, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 17, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.65365928736357282, intercept_m: 0.0084919866673359226, angle_deg: 33.171010807391056, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.79161194335068685, intercept_m: 0.0096721698192047158, angle_deg: 38.365557906564703, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 27, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.8779079707180143, intercept_m: 0.009520388805241, angle_deg: 41.280154989991672, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.82102231793454761, intercept_m: 0.0099062660058290269, angle_deg: 39.386759293071727, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.82102231793454761, intercept_m: 0.0099062660058290269, angle_deg: 39.386759293071727, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.92959504968156093, intercept_m: 0.010602148240355816, angle_deg: 42.910381334244967, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.79776530931474909, intercept_m: 0.0092242295048452702, angle_deg: 38.581650942322732, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
  profile:
    - [0.00050000000000000001, 0.0070007154676500942]
    - [0.0015, 0.0069384145044169227]
    - [0.0025000000000000001, 0.0069603640161731671]
    - [0.0035000000000000001, 0.0064677196498598623]
    - [0.0045000000000000005, 0.005587381286713264]
    - [0.0054999999999999997, 0.0049001726886930353]
    - [0.0065000000000000006, 0.0040176015628759004]
    - [0.0074999999999999997, 0.0033923499593817063]
    - [0.0085000000000000006, 0.0025620709322623464]
    - [0.0094999999999999998, 0.0018777057407952681]
    - [0.010500000000000001, 0.001262715274822817]
    - [0.0115, 0.00088056586395220658]
    - [0.012500000000000001, 0.00074561834834169845]
