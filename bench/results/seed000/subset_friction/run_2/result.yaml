ok: true
error: ""
angle_deg: 32.763123789622384
angle_std_deg: 4.0468280844450195
particles: 5018
simulated_time: 0.45000218929158736
wall_time: 305.18943117100002
steps: 302625
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 32.763123789622384
  angle_of_repose_std_deg: 4.0468280844450195
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.29000141087547343
  funnel_outlet_height_m: 0.010854668958257509
  kinetic_energy_per_particle_j: 6.3993877981416553e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0068316435795593121
  pile_radius_m: 0.011458217641796936
  profile_angle_deg: .nan
  settle_end_time_s: 0.094000457318356379
  sides_fitted: 20
  simulated_time_s: 0.45000218929158736
  steps: 302625
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 305.18943117100002
measurement:
  mean_deg: 32.763123789622384
  std_deg: 4.0468280844450195
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0068316435795593121
  pile_height_m: 0.0068316435795593121
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.004831643579559312
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 20
  n_sides_skipped: 52
  representative_section: 1
  representative_azimuth_rad: 0.087266462599716474
  side_angles_deg: [30.304006890754991, 33.321557234931738, 31.129745704330787, 33.321557234931738, 33.244327229639374, 28.962914794232734, 31.665834424068731, 38.434116149899133, 29.683918720146295, 37.069127013898694, 37.804796406831095, 27.365550577721997, 27.3690320305654, 27.37700766519599, 28.30464098346653, 33.783894402033525, 40.57003194340809, 38.200619886801555, 33.627312826567909, 33.722483673021465]
  warnings:
    - "52 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.58444663620736781, intercept_m: 0.0078558026430582146, angle_deg: 30.304006890754991, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.65741594526384683, intercept_m: 0.0088399359379856633, angle_deg: 33.321557234931738, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.60394686993445723, intercept_m: 0.0080206816500004267, angle_deg: 31.129745704330787, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.65741594526384683, intercept_m: 0.0088399359379856633, angle_deg: 33.321557234931738, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.65548717104846521, intercept_m: 0.0084323875451645242, angle_deg: 33.244327229639374, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 19, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.55346322003064508, intercept_m: 0.0078765357692398355, angle_deg: 28.962914794232734, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.61678913271680824, intercept_m: 0.0080909535657183434, angle_deg: 31.665834424068731, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 20, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.79356018488551361, intercept_m: 0.0096804394656874113, angle_deg: 38.434116149899133, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.57001800301871042, intercept_m: 0.0077198607272706997, angle_deg: 29.683918720146295, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.75544736636217924, intercept_m: 0.0090591938768061677, angle_deg: 37.069127013898694, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.77581360123284759, intercept_m: 0.0092245231481383749, angle_deg: 37.804796406831095, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.51758819759810715, intercept_m: 0.0075342348280217119, angle_deg: 27.365550577721997, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 12, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.51766524104486411, intercept_m: 0.0075344861041026518, angle_deg: 27.3690320305654, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 12, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.51784175758090878, intercept_m: 0.0075350623030629579, angle_deg: 27.37700766519599, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 11, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.53854901233270658, intercept_m: 0.0076647672907372679, angle_deg: 28.30464098346653, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.66903465874488, intercept_m: 0.0085137084098966774, angle_deg: 33.783894402033525, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 15, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.85619678622088646, intercept_m: 0.010004958801461376, angle_deg: 40.57003194340809, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.78693992260742562, intercept_m: 0.0094342042753879883, angle_deg: 38.200619886801555, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.66508575487602717, intercept_m: 0.0083480994362248283, angle_deg: 33.627312826567909, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 24, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.6674841962707746, intercept_m: 0.0084731140704004566, angle_deg: 33.722483673021465, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 11, converged: true}
  profile:
    - [0.00050000000000000001, 0.0066795795748750449]
    - [0.0015, 0.0062898924019296233]
    - [0.0025000000000000001, 0.0061024307764164657]
    - [0.0035000000000000001, 0.0058599455869592634]
    - [0.0045000000000000005, 0.0055443583692004628]
    - [0.0054999999999999997, 0.0050517793912415714]
    - [0.0065000000000000006, 0.0042419548032340913]
    - [0.0074999999999999997, 0.0033866598638121895]
    - [0.0085000000000000006, 0.0026306045814320825]
    - [0.0094999999999999998, 0.0020115498585430466]
    - [0.010500000000000001, 0.0013834569772572852]
    - [0.0115, 0.0010038586287722934]
    - [0.012500000000000001, 0.00085059270367815964]
    - [0.0135, 0.00091742706646104431]
