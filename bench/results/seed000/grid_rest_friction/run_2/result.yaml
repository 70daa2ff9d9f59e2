ok: true
error: ""
angle_deg: 37.297861804227111
angle_std_deg: 3.2923771231744809
particles: 5018
simulated_time: 0.42600207252917027
wall_time: 208.638562734
steps: 286485
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 37.297861804227111
  angle_of_repose_std_deg: 3.2923771231744809
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.2960014400660777
  funnel_outlet_height_m: 0.010701936713165104
  kinetic_energy_per_particle_j: 9.3976230828039594e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0073814536178648926
  pile_radius_m: 0.011153244849625479
  profile_angle_deg: .nan
  settle_end_time_s: 0.088000428127808103
  sides_fitted: 20
  simulated_time_s: 0.42600207252917027
  steps: 286485
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 208.638562734
measurement:
  mean_deg: 37.297861804227111
  std_deg: 3.2923771231744809
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0073814536178648926
  pile_height_m: 0.0073814536178648926
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0053814536178648925
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 20
  n_sides_skipped: 52
  representative_section: 11
  representative_azimuth_rad: 0.95993108859688114
  side_angles_deg: [35.839140241537415, 33.869206460712192, 37.189703246951517, 35.656098531643046, 35.656098531643046, 29.792026194076634, 36.593009252000591, 36.593009252000591, 36.593009252000591, 37.733686734896679, 39.691278150158702, 37.646642424635367, 41.811833789317014, 36.092310205827069, 34.361154476734391, 42.946699815332749, 36.289684110469558, 44.85442301361374, 38.332031657963761, 38.416190743027556]
  warnings:
    - "52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.72226172087439888, intercept_m: 0.0085919625523584713, angle_deg: 35.839140241537415, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 4, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.6711922627894612, intercept_m: 0.0082709887323520088, angle_deg: 33.869206460712192, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.75875809935972482, intercept_m: 0.0089275659580853577, angle_deg: 37.189703246951517, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.71741167144910001, intercept_m: 0.0087226115638136675, angle_deg: 35.656098531643046, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.71741167144910001, intercept_m: 0.0087226115638136675, angle_deg: 35.656098531643046, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.57252059920228338, intercept_m: 0.0079219830361713425, angle_deg: 29.792026194076634, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.74247625137707063, intercept_m: 0.0094599286055821082, angle_deg: 36.593009252000591, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.74247625137707063, intercept_m: 0.0094599286055821082, angle_deg: 36.593009252000591, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.74247625137707063, intercept_m: 0.0094599286055821082, angle_deg: 36.593009252000591, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.77382741435193958, intercept_m: 0.0095348202361654217, angle_deg: 37.733686734896679, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.82995888058820566, intercept_m: 0.010018063040111633, angle_deg: 39.691278150158702, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.77140133848124137, intercept_m: 0.009513413003657184, angle_deg: 37.646642424635367, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.89447490957920039, intercept_m: 0.010477328839478836, angle_deg: 41.811833789317014, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.72900698266745567, intercept_m: 0.008819557678849628, angle_deg: 36.092310205827069, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 23, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.68371890907487809, intercept_m: 0.0087077644154956654, angle_deg: 34.361154476734391, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 4, iterations: 18, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.9307773865495137, intercept_m: 0.010369743103010545, angle_deg: 42.946699815332749, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.73429586610524189, intercept_m: 0.0092484947524662103, angle_deg: 36.289684110469558, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.99493127224948708, intercept_m: 0.010795179984305398, angle_deg: 44.85442301361374, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.79066056068902169, intercept_m: 0.0096698585660627764, angle_deg: 38.332031657963761, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 8, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.79305043595379243, intercept_m: 0.0096903778182494821, angle_deg: 38.416190743027556, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 8, converged: true}
  profile:
    - [0.00050000000000000001, 0.0070936248215800564]
    - [0.0015, 0.0072009559909105673]
    - [0.0025000000000000001, 0.0069534441029979067]
    - [0.0035000000000000001, 0.0065557900500301343]
    - [0.0045000000000000005, 0.0059316306019078701]
    - [0.0054999999999999997, 0.0051840892422812144]
    - [0.0065000000000000006, 0.0043312336770842293]
    - [0.0074999999999999997, 0.0035671309902872853]
    - [0.0085000000000000006, 0.0026144965347877254]
    - [0.0094999999999999998, 0.001683858657408009]
    - [0.010500000000000001, 0.0012325309294857316]
    - [0.0115, 0.00082202439042516841]
    - [0.012500000000000001, 0.00080424077245785637]
