ok: true
error: ""
angle_deg: 42.315850827082564
angle_std_deg: 3.1867641932678628
particles: 14960
simulated_time: 0.91000442723791486
wall_time: 3029.5287988790001
steps: 611975
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 42.315850827082564
  angle_of_repose_std_deg: 3.1867641932678628
  clumps_fjs1_elongated: 777
  clumps_fjs1_flat: 748
  clumps_fjs1_general: 727
  clumps_fjs1_sphere_like: 748
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.69200336664595963
  funnel_outlet_height_m: 0.016834567729582663
  kinetic_energy_per_particle_j: 8.3858781940356497e-12
  particles_in_funnel: 0
  particles_in_pile: 14960
  particles_lost: 0
  pile_height_m: 0.011389481955285941
  pile_radius_m: 0.015586484315931227
  profile_angle_deg: 41.588992896062742
  settle_end_time_s: 0.10800052542963569
  sides_fitted: 72
  simulated_time_s: 0.91000442723791486
  steps: 611975
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 3029.5287988790001
measurement:
  mean_deg: 42.315850827082564
  std_deg: 3.1867641932678628
  profile_angle_deg: 41.588992896062742
  d50_m: 0.001
  apex_z_m: 0.011389481955285941
  pile_height_m: 0.011389481955285941
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0093894819552859405
  crop_reduced: false
  n_particles: 14960
  n_particles_above_plate: 14960
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 26
  representative_azimuth_rad: 2.2689280275926285
  side_angles_deg: [39.098112073979401, 43.234507033222826, 41.045531627758244, 43.32340002032489, 40.962870845351148, 40.612149672486602, 39.508144627883325, 42.065972981132006, 39.651739031682261, 41.031181808595292, 43.346583097115165, 43.634773324320328, 46.976754401252755, 43.39663597302944, 46.091077785986094, 47.269877076522533, 45.296239452472129, 47.269877076522533, 44.336963973840291, 47.200460182241592, 41.960505987081177, 41.936970263852892, 39.226595157353287, 41.518899792417415, 39.226595157353287, 38.207603887516562, 38.077287697608092, 37.764323643489234, 41.307774083483586, 39.401907821151184, 44.764611703040465, 39.098593852663662, 49.158962495563053, 38.986189557847055, 44.48411435081286, 37.951608336116195, 50.313087829680725, 40.338889025186404, 44.282127038960482, 41.978315763993436, 42.721898559440504, 42.807676428081535, 42.829853086292445, 44.737054334927436, 42.30896824263165, 45.866276987023177, 42.190717582743773, 47.479309831641963, 39.345573441471139, 47.003349715877874, 38.158578405069065, 45.765032070871015, 37.980051794111155, 46.7986555200156, 41.553809900751347, 45.581053861258532, 42.826518190992438, 43.300289171273029, 43.955033854826553, 44.760112304349185, 46.994212644636356, 41.540170447423471, 44.067640327533695, 40.002836925743502, 40.565761500290876, 39.252181950011845, 39.481027500520689, 38.136044175605292, 38.459792415674023, 36.962783238301903, 40.506347089844844, 37.464832539818723]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.81262324436801148, intercept_m: 0.014044326010562868, angle_deg: 39.098112073979401, r_min_m: 0.0065000000000000006, r_max_m: 0.014500000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.94019650582024894, intercept_m: 0.014005318349385364, angle_deg: 43.234507033222826, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 28, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.87068288442266539, intercept_m: 0.01452289920116406, angle_deg: 41.045531627758244, r_min_m: 0.0065000000000000006, r_max_m: 0.014500000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.94312371016839602, intercept_m: 0.013960512541969295, angle_deg: 43.32340002032489, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.86814966523889481, intercept_m: 0.014254573598809878, angle_deg: 40.962870845351148, r_min_m: 0.0065000000000000006, r_max_m: 0.014500000000000001, n_points: 9, n_inliers: 6, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.85747155863604962, intercept_m: 0.013265609339210175, angle_deg: 40.612149672486602, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.82457516001816766, intercept_m: 0.014038111172322931, angle_deg: 39.508144627883325, r_min_m: 0.0065000000000000006, r_max_m: 0.014500000000000001, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.90249116347236458, intercept_m: 0.013655069826300284, angle_deg: 42.065972981132006, r_min_m: 0.0045000000000000005, r_max_m: 0.012500000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.82879410533823927, intercept_m: 0.014241261386065789, angle_deg: 39.651739031682261, r_min_m: 0.0065000000000000006, r_max_m: 0.014500000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.87024266430044217, intercept_m: 0.013397689526425456, angle_deg: 41.031181808595292, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.94388852633996434, intercept_m: 0.015218447705189276, angle_deg: 43.346583097115165, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.95344508453464716, intercept_m: 0.014088207525084237, angle_deg: 43.634773324320328, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.0714968182935107, intercept_m: 0.016177947129217433, angle_deg: 46.976754401252755, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.94554177887695279, intercept_m: 0.013939676070335236, angle_deg: 43.39663597302944, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.0388299277148449, intercept_m: 0.01565245099356365, angle_deg: 46.091077785986094, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0825471018073085, intercept_m: 0.015171736561545666, angle_deg: 47.269877076522533, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.0103945437332003, intercept_m: 0.015186316547199916, angle_deg: 45.296239452472129, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0825471018073085, intercept_m: 0.015171736561545666, angle_deg: 47.269877076522533, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.97711943283281211, intercept_m: 0.014746137857976918, angle_deg: 44.336963973840291, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 5, iterations: 23, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.0799191645138231, intercept_m: 0.015117837440604215, angle_deg: 47.200460182241592, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.89915668283301853, intercept_m: 0.014241553106222963, angle_deg: 41.960505987081177, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.89841407601759737, intercept_m: 0.013710479578210612, angle_deg: 41.936970263852892, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.81635331905005259, intercept_m: 0.013572627363670977, angle_deg: 39.226595157353287, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.88531349689261529, intercept_m: 0.013591686585417869, angle_deg: 41.518899792417415, r_min_m: 0.0045000000000000005, r_max_m: 0.012500000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.81635331905005259, intercept_m: 0.013572627363670977, angle_deg: 39.226595157353287, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.78713732107047429, intercept_m: 0.012803029758762253, angle_deg: 38.207603887516562, r_min_m: 0.0045000000000000005, r_max_m: 0.0135, n_points: 10, n_inliers: 9, iterations: 26, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.78346023788106345, intercept_m: 0.013302707752320007, angle_deg: 38.077287697608092, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 6, iterations: 42, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.77468267528844481, intercept_m: 0.012683228533095442, angle_deg: 37.764323643489234, r_min_m: 0.0045000000000000005, r_max_m: 0.0135, n_points: 10, n_inliers: 9, iterations: 32, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.87876189847786312, intercept_m: 0.014105524524401614, angle_deg: 41.307774083483586, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.82146502626541951, intercept_m: 0.013359248787325169, angle_deg: 39.401907821151184, r_min_m: 0.0045000000000000005, r_max_m: 0.0135, n_points: 10, n_inliers: 8, iterations: 50, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.99181697070247443, intercept_m: 0.015441773807683619, angle_deg: 44.764611703040465, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 7, iterations: 25, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.81263720577774723, intercept_m: 0.013160287506238219, angle_deg: 39.098593852663662, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.1568350018408273, intercept_m: 0.017117954726216456, angle_deg: 49.158962495563053, r_min_m: 0.0074999999999999997, r_max_m: 0.012500000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.80938501287816234, intercept_m: 0.013209546002919927, angle_deg: 38.986189557847055, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 20, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.98215240938737391, intercept_m: 0.014729633686110064, angle_deg: 44.48411435081286, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 20, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.77992638303897377, intercept_m: 0.012947116482291122, angle_deg: 37.951608336116195, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.2050658095793183, intercept_m: 0.016809640944926655, angle_deg: 50.313087829680725, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.84922924337906258, intercept_m: 0.013621239789714282, angle_deg: 40.338889025186404, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.97525030635781207, intercept_m: 0.014525980626935567, angle_deg: 44.282127038960482, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.89971898742312095, intercept_m: 0.014109208788335052, angle_deg: 41.978315763993436, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.92348134185579211, intercept_m: 0.014130582709300125, angle_deg: 42.721898559440504, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.92625904930997416, intercept_m: 0.014374247564313578, angle_deg: 42.807676428081535, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.9269784396555989, intercept_m: 0.014287604082819556, angle_deg: 42.829853086292445, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.99086333125550263, intercept_m: 0.015240693288815894, angle_deg: 44.737054334927436, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.91021615300812109, intercept_m: 0.014276499721226901, angle_deg: 42.30896824263165, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.0307053571939169, intercept_m: 0.015551757236270496, angle_deg: 45.866276987023177, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 6, iterations: 19, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.90644946299850737, intercept_m: 0.014608477866431532, angle_deg: 42.190717582743773, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.0905176337966007, intercept_m: 0.016220042631943796, angle_deg: 47.479309831641963, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 5, iterations: 28, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.81981965242522437, intercept_m: 0.013793569741996876, angle_deg: 39.345573441471139, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.072494413101492, intercept_m: 0.016103336999538864, angle_deg: 47.003349715877874, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 29, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.78575244557124335, intercept_m: 0.013506916655459155, angle_deg: 38.158578405069065, r_min_m: 0.0054999999999999997, r_max_m: 0.014500000000000001, n_points: 10, n_inliers: 9, iterations: 14, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.0270676822289431, intercept_m: 0.015822628165075323, angle_deg: 45.765032070871015, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.78072509655903521, intercept_m: 0.013512051694722084, angle_deg: 37.980051794111155, r_min_m: 0.0054999999999999997, r_max_m: 0.014500000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.0648417661063878, intercept_m: 0.016233337226822374, angle_deg: 46.7986555200156, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.88640093421555655, intercept_m: 0.014599049698980201, angle_deg: 41.553809900751347, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.0204911151095293, intercept_m: 0.015854555530957139, angle_deg: 45.581053861258532, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.92687022575626288, intercept_m: 0.014968338409079768, angle_deg: 42.826518190992438, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 6, iterations: 16, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.94236185758380375, intercept_m: 0.01515819672955248, angle_deg: 43.300289171273029, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 7, iterations: 24, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.96417323999503624, intercept_m: 0.015204222369796957, angle_deg: 43.955033854826553, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.99166120414825332, intercept_m: 0.015314421912894161, angle_deg: 44.760112304349185, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0721515680318554, intercept_m: 0.016072839580822999, angle_deg: 46.994212644636356, r_min_m: 0.0065000000000000006, r_max_m: 0.012500000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.8859759304123217, intercept_m: 0.014619737604783044, angle_deg: 41.540170447423471, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 6, iterations: 43, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.96797285047392911, intercept_m: 0.015335454397314872, angle_deg: 44.067640327533695, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.83918401038574908, intercept_m: 0.014049151366350141, angle_deg: 40.002836925743502, r_min_m: 0.0065000000000000006, r_max_m: 0.0135, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.85606762283039461, intercept_m: 0.013939776529289939, angle_deg: 40.565761500290876, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.81709777566348252, intercept_m: 0.013690869518129232, angle_deg: 39.252181950011845, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 8, iterations: 28, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.82378039029880401, intercept_m: 0.013445953045897172, angle_deg: 39.481027500520689, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.785116521587648, intercept_m: 0.013418686618263193, angle_deg: 38.136044175605292, r_min_m: 0.0054999999999999997, r_max_m: 0.014500000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.79429078790249008, intercept_m: 0.013066239397867017, angle_deg: 38.459792415674023, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 9, iterations: 20, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.75253614743385566, intercept_m: 0.013313515123775052, angle_deg: 36.962783238301903, r_min_m: 0.0054999999999999997, r_max_m: 0.014500000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.85427228836274294, intercept_m: 0.013627590062631683, angle_deg: 40.506347089844844, r_min_m: 0.0054999999999999997, r_max_m: 0.0135, n_points: 9, n_inliers: 7, iterations: 19, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.76635226630509101, intercept_m: 0.013617701979800566, angle_deg: 37.464832539818723, r_min_m: 0.0054999999999999997, r_max_m: 0.014500000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
  profile:
    - [0.00050000000000000001, 0.011124841935747722]
    - [0.0015, 0.010734111843884781]
    - [0.0025000000000000001, 0.010677819215316988]
    - [0.0035000000000000001, 0.010527322591209348]
    - [0.0045000000000000005, 0.010200460129741108]
    - [0.0054999999999999997, 0.009206915785123759]
    - [0.0065000000000000006, 0.0082403006891482548]
    - [0.0074999999999999997, 0.0075800094980336095]
    - [0.0085000000000000006, 0.0068934585144637206]
    - [0.0094999999999999998, 0.0058640416324533158]
    - [0.010500000000000001, 0.0046248179137237354]
    - [0.0115, 0.00380171732418812]
    - [0.012500000000000001, 0.0030758568819784921]
    - [0.0135, 0.0022022890868261132]
    - [0.014500000000000001, 0.0015578316743416242]
    - [0.0155, 0.0011932285244159815]
    - [0.016500000000000001, 0.00089242027303712275]
    - [0.017500000000000002, 0.00069504947078715903]
    - [0.018499999999999999, 0.00073364389280295643]
    - [0.0195, 0.00068269818758498783]
