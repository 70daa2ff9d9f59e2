ok: true
error: ""
angle_deg: 40.540116839030141
angle_std_deg: 2.7395074715689995
particles: 5018
simulated_time: 0.46400225740299733
wall_time: 326.72355365099997
steps: 312040
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 22 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 40.540116839030141
  angle_of_repose_std_deg: 2.7395074715689995
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.33000160547950191
  funnel_outlet_height_m: 0.011372954445755656
  kinetic_energy_per_particle_j: 8.8507729418990672e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0081140822433118619
  pile_radius_m: 0.012104293932791957
  profile_angle_deg: 41.649600555949618
  settle_end_time_s: 0.098000476778721896
  sides_fitted: 50
  simulated_time_s: 0.46400225740299733
  steps: 312040
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 326.72355365099997
measurement:
  mean_deg: 40.540116839030141
  std_deg: 2.7395074715689995
  profile_angle_deg: 41.649600555949618
  d50_m: 0.001
  apex_z_m: 0.0081140822433118619
  pile_height_m: 0.0081140822433118619
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0061140822433118618
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 50
  n_sides_skipped: 22
  representative_section: 31
  representative_azimuth_rad: 2.7052603405912108
  side_angles_deg: [43.940008216071114, 48.301248714276646, 43.950612472783831, 44.158323770212114, 43.462280544717771, 37.862434038454694, 43.273157207262479, 38.909329355081027, 41.418017827212239, 42.6547134123376, 41.42212044438979, 39.880241283009553, 38.834728049977556, 39.638011196200367, 38.988893220181353, 43.989031487115184, 43.989031487115184, 41.891533881614571, 41.456144111421189, 41.628617733318194, 41.573095391186563, 40.879727014403805, 38.396434991707281, 38.207698977027881, 40.085786335646894, 40.085786335646894, 38.264295825124648, 38.427338763119359, 35.645742159501509, 35.645742159501509, 40.21612362391631, 37.700153350528616, 36.694262334156903, 36.661348005841099, 38.572228148426312, 39.363238811450344, 47.990909293487888, 37.412169012993679, 37.440930713765084, 37.412169012993679, 40.673318931628103, 40.227235055893104, 40.673318931628103, 41.796713683832721, 40.673318931628103, 41.8638335434472, 40.461599725696097, 42.032154802324278, 40.248534829926399, 42.032154802324278]
  warnings:
    - "22 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.96366732846939296, intercept_m: 0.010438025958072358, angle_deg: 43.940008216071114, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.1224246454033728, intercept_m: 0.011510289277321513, angle_deg: 48.301248714276646, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.96402434601102749, intercept_m: 0.010472686503668758, angle_deg: 43.950612472783831, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.97104324944156095, intercept_m: 0.010621248708527065, angle_deg: 44.158323770212114, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 23, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.9477141718072043, intercept_m: 0.010381750521424506, angle_deg: 43.462280544717771, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.77742630471192886, intercept_m: 0.0094203885826229239, angle_deg: 37.862434038454694, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.9414681871006837, intercept_m: 0.010288423607553509, angle_deg: 43.273157207262479, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.80716715770096858, intercept_m: 0.0097144829168918801, angle_deg: 38.909329355081027, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.88217764033010893, intercept_m: 0.010019244791582397, angle_deg: 41.418017827212239, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.9213110731014762, intercept_m: 0.010702427132030493, angle_deg: 42.6547134123376, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 24, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.88230497759991355, intercept_m: 0.010017064688520148, angle_deg: 41.42212044438979, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.83554400438127685, intercept_m: 0.010387895487837633, angle_deg: 39.880241283009553, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 22, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.8050190731205753, intercept_m: 0.0094811731313305045, angle_deg: 38.834728049977556, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 22, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.82839001128155809, intercept_m: 0.010268642027719124, angle_deg: 39.638011196200367, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.8094631165983317, intercept_m: 0.0095146222211590793, angle_deg: 38.988893220181353, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.96531888133854338, intercept_m: 0.010305332906160401, angle_deg: 43.989031487115184, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 20, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.96531888133854338, intercept_m: 0.010305332906160401, angle_deg: 43.989031487115184, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 20, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.89698200160997876, intercept_m: 0.0096861241776217896, angle_deg: 41.891533881614571, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 3, iterations: 7, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.88336162660371098, intercept_m: 0.0097552206183134788, angle_deg: 41.456144111421189, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 50, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.8887351322793281, intercept_m: 0.0098115223977397435, angle_deg: 41.628617733318194, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 22, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.88700217408804616, intercept_m: 0.0097990582281552666, angle_deg: 41.573095391186563, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.86560803585182966, intercept_m: 0.0096962195630196993, angle_deg: 40.879727014403805, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.79248893002114573, intercept_m: 0.0093364617439772816, angle_deg: 38.396434991707281, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.78714000897810232, intercept_m: 0.0094000404511302791, angle_deg: 38.207698977027881, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.84165429550463211, intercept_m: 0.009714781221338056, angle_deg: 40.085786335646894, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.84165429550463211, intercept_m: 0.009714781221338056, angle_deg: 40.085786335646894, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 11, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.78874108698012968, intercept_m: 0.0092615071606206353, angle_deg: 38.264295825124648, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.79336742502381541, intercept_m: 0.0093050533958803552, angle_deg: 38.427338763119359, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.71713792439363055, intercept_m: 0.0089128100761461885, angle_deg: 35.645742159501509, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.71713792439363055, intercept_m: 0.0089128100761461885, angle_deg: 35.645742159501509, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.84554800973865218, intercept_m: 0.0096818400326985424, angle_deg: 40.21612362391631, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.77289210622820126, intercept_m: 0.0093617205797949382, angle_deg: 37.700153350528616, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.74522126153026624, intercept_m: 0.0090872639237485047, angle_deg: 36.694262334156903, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.74432814940949088, intercept_m: 0.0091165543686234918, angle_deg: 36.661348005841099, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.79749621942240689, intercept_m: 0.0093757943118800875, angle_deg: 38.572228148426312, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.82033532408202758, intercept_m: 0.0095368942338468089, angle_deg: 39.363238811450344, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.1102582103062646, intercept_m: 0.011484200058641888, angle_deg: 47.990909293487888, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 19, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.76489432685014735, intercept_m: 0.0090246646697839331, angle_deg: 37.412169012993679, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 26, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.76569031274781663, intercept_m: 0.0095592672896476494, angle_deg: 37.440930713765084, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.76489432685014735, intercept_m: 0.0090246646697839331, angle_deg: 37.412169012993679, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 26, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.85932582632159682, intercept_m: 0.010373719321381798, angle_deg: 40.673318931628103, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.8458806466595713, intercept_m: 0.0098087930846704249, angle_deg: 40.227235055893104, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.85932582632159682, intercept_m: 0.010373719321381798, angle_deg: 40.673318931628103, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.89399998702244199, intercept_m: 0.010166542151726531, angle_deg: 41.796713683832721, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.85932582632159682, intercept_m: 0.010373719321381798, angle_deg: 40.673318931628103, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.89610993526421912, intercept_m: 0.010112939313884959, angle_deg: 41.8638335434472, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.85292224904248848, intercept_m: 0.010067835949246502, angle_deg: 40.461599725696097, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.90142075138562294, intercept_m: 0.010135396732419271, angle_deg: 42.032154802324278, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.84651859168624155, intercept_m: 0.0099597098685628438, angle_deg: 40.248534829926399, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 12, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.90142075138562294, intercept_m: 0.010135396732419271, angle_deg: 42.032154802324278, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
  profile:
    - [0.00050000000000000001, 0.007258756814888725]
    - [0.0015, 0.0073821812042265435]
    - [0.0025000000000000001, 0.0070754905304363592]
    - [0.0035000000000000001, 0.0067466904177760703]
    - [0.0045000000000000005, 0.0060642766301089775]
    - [0.0054999999999999997, 0.0054385045162716064]
    - [0.0065000000000000006, 0.0042742516023006206]
    - [0.0074999999999999997, 0.003359261835915687]
    - [0.0085000000000000006, 0.0025208090750758281]
    - [0.0094999999999999998, 0.0016572151455167439]
    - [0.010500000000000001, 0.0010800511652714409]
    - [0.0115, 0.00091644055616654861]
    - [0.012500000000000001, 0.00074682843992720008]
    - [0.0135, 0.0008533787863865427]
