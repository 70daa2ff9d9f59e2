ok: true
error: ""
angle_deg: 39.760283944662106
angle_std_deg: 1.7433610566880764
particles: 5018
simulated_time: 0.44600216983118451
wall_time: 225.57739679599999
steps: 299935
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 39.760283944662106
  angle_of_repose_std_deg: 1.7433610566880764
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.32000155682849479
  funnel_outlet_height_m: 0.010741355931423181
  kinetic_energy_per_particle_j: 9.4316710779663708e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0077699907854146292
  pile_radius_m: 0.010998126257628818
  profile_angle_deg: .nan
  settle_end_time_s: 0.10400050596927017
  sides_fitted: 26
  simulated_time_s: 0.44600216983118451
  steps: 299935
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 225.57739679599999
measurement:
  mean_deg: 39.760283944662106
  std_deg: 1.7433610566880764
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0077699907854146292
  pile_height_m: 0.0077699907854146292
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0057699907854146292
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 26
  n_sides_skipped: 46
  representative_section: 5
  representative_azimuth_rad: 0.43633231299858238
  side_angles_deg: [43.469432127549929, 42.763495544527821, 40.156659381771917, 40.811459306803165, 37.903621791157057, 41.090179485219693, 38.505396868438922, 39.477662075239706, 38.505396868438922, 39.106354618014805, 37.598625355428965, 39.106354618014805, 38.188803337659394, 39.987290381698699, 40.300624413371011, 37.961545863131214, 38.434610585252834, 41.880497167366613, 41.880497167366613, 40.243800682894943, 35.659302847880227, 39.791494401086005, 41.33187027121339, 39.704776715349155, 39.066924261559691, 40.840706424779476]
  warnings:
    - "46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.94795112590808728, intercept_m: 0.010603211043539108, angle_deg: 43.469432127549929, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.92482739832977023, intercept_m: 0.010526970477288016, angle_deg: 42.763495544527821, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.84376971276099111, intercept_m: 0.0095179514112471806, angle_deg: 40.156659381771917, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.86352592494544789, intercept_m: 0.0097392108163904794, angle_deg: 40.811459306803165, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.77858028585743499, intercept_m: 0.009085204713342631, angle_deg: 37.903621791157057, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 14, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.87205380917645769, intercept_m: 0.0098877009478280063, angle_deg: 41.090179485219693, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.79558971902819375, intercept_m: 0.0091182631233869826, angle_deg: 38.505396868438922, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 8, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.82368179704896316, intercept_m: 0.0096827964971161872, angle_deg: 39.477662075239706, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.79558971902819375, intercept_m: 0.0091182631233869826, angle_deg: 38.505396868438922, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 8, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.81286213041096789, intercept_m: 0.0096074873233015119, angle_deg: 39.106354618014805, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.77006545223663436, intercept_m: 0.0091726058384367683, angle_deg: 37.598625355428965, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.81286213041096789, intercept_m: 0.0096074873233015119, angle_deg: 39.106354618014805, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.78660602137541513, intercept_m: 0.0093864047177376897, angle_deg: 38.188803337659394, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.83872169268996577, intercept_m: 0.009711617173139132, angle_deg: 39.987290381698699, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.84808040907621152, intercept_m: 0.0098741595770044602, angle_deg: 40.300624413371011, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.78020536588585154, intercept_m: 0.0096549803386496401, angle_deg: 37.961545863131214, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.79357424884440109, intercept_m: 0.0097241177954080892, angle_deg: 38.434610585252834, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 19, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.89663445145425025, intercept_m: 0.010433665470450807, angle_deg: 41.880497167366613, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.89663445145425025, intercept_m: 0.010433665470450807, angle_deg: 41.880497167366613, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.84637676555514318, intercept_m: 0.0099801569401815182, angle_deg: 40.243800682894943, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 20, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.71749638461510223, intercept_m: 0.0085013677633414587, angle_deg: 35.659302847880227, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.83291711961880477, intercept_m: 0.0092902263121258724, angle_deg: 39.791494401086005, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 22, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.8795074960804814, intercept_m: 0.010117067699962885, angle_deg: 41.33187027121339, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.83035683772249036, intercept_m: 0.0099444135471288882, angle_deg: 39.704776715349155, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 16, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.81171986198074819, intercept_m: 0.0094352723739928278, angle_deg: 39.066924261559691, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.86441741367000524, intercept_m: 0.010196273109142532, angle_deg: 40.840706424779476, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
  profile:
    - [0.00050000000000000001, 0.0069598337635546036]
    - [0.0015, 0.007372564921980811]
    - [0.0025000000000000001, 0.007180431340674186]
    - [0.0035000000000000001, 0.0065465482458229272]
    - [0.0045000000000000005, 0.00592881155990719]
    - [0.0054999999999999997, 0.0052029893379257619]
    - [0.0065000000000000006, 0.0043282699558846423]
    - [0.0074999999999999997, 0.003421592898566023]
    - [0.0085000000000000006, 0.002428102785298006]
    - [0.0094999999999999998, 0.0016261162461897402]
    - [0.010500000000000001, 0.0011007574922997552]
    - [0.0115, 0.00090428719838680648]
    - [0.012500000000000001, 0.00098948428946160844]
