ok: true
error: ""
angle_deg: 36.074645735561369
angle_std_deg: 3.9746924640139838
particles: 5018
simulated_time: 0.40200195576675318
wall_time: 1130.6903375909999
steps: 270345
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 36.074645735561369
  angle_of_repose_std_deg: 3.9746924640139838
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.28600139141507058
  funnel_outlet_height_m: 0.010071203533427034
  kinetic_energy_per_particle_j: 9.3025565394276401e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0072555751017414271
  pile_radius_m: 0.010512735790812728
  profile_angle_deg: .nan
  settle_end_time_s: 0.096000467048539137
  sides_fitted: 26
  simulated_time_s: 0.40200195576675318
  steps: 270345
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 1130.6903375909999
measurement:
  mean_deg: 36.074645735561369
  std_deg: 3.9746924640139838
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0072555751017414271
  pile_height_m: 0.0072555751017414271
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0052555751017414271
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 26
  n_sides_skipped: 46
  representative_section: 22
  representative_azimuth_rad: 1.9198621771937623
  side_angles_deg: [29.541535234011139, 35.404342876501019, 31.89185078615029, 31.89185078615029, 31.89185078615029, 39.060377431991284, 36.740692163862832, 42.701596771064033, 43.009409214397465, 40.700069650288455, 40.689028580765758, 32.565710258105433, 33.135819584567386, 37.156847907285886, 30.893545718542374, 37.498817893244443, 37.178561543479802, 38.073887268767947, 39.208712969882107, 34.203488448106768, 35.183448939489189, 35.968129698329612, 34.115835422198849, 32.271462239031536, 33.235300118019801, 43.728616834211692]
  warnings:
    - "46 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.56673014576060354, intercept_m: 0.0078946529881016303, angle_deg: 29.541535234011139, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.71077709393199062, intercept_m: 0.009034397768746049, angle_deg: 35.404342876501019, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 10, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.62224786107551289, intercept_m: 0.0083651066537567282, angle_deg: 31.89185078615029, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.62224786107551289, intercept_m: 0.0083651066537567282, angle_deg: 31.89185078615029, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.62224786107551289, intercept_m: 0.0083651066537567282, angle_deg: 31.89185078615029, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.81153032869646924, intercept_m: 0.0095754588280179791, angle_deg: 39.060377431991284, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.74648241039655894, intercept_m: 0.0087369250574515934, angle_deg: 36.740692163862832, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.92282504200230753, intercept_m: 0.0094701561588204346, angle_deg: 42.701596771064033, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 4, iterations: 21, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.9328221596248063, intercept_m: 0.010489106519146309, angle_deg: 43.009409214397465, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.86013780954415919, intercept_m: 0.010049440862455817, angle_deg: 40.700069650288455, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.85980259325514452, intercept_m: 0.0098473118702759512, angle_deg: 40.689028580765758, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.63868376378950931, intercept_m: 0.0081319176507013875, angle_deg: 32.565710258105433, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.65278300568107672, intercept_m: 0.0082507077832534338, angle_deg: 33.135819584567386, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.75785492456213299, intercept_m: 0.0089471491142944903, angle_deg: 37.156847907285886, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 39, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.59833466617772035, intercept_m: 0.0082246547838008902, angle_deg: 30.893545718542374, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.76729420911617063, intercept_m: 0.0090396005485521205, angle_deg: 37.498817893244443, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 28, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.75845173217358886, intercept_m: 0.0092596428981541207, angle_deg: 37.178561543479802, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.7833644648453999, intercept_m: 0.0096095631286009162, angle_deg: 38.073887268767947, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.81583335277418301, intercept_m: 0.0091069696547817231, angle_deg: 39.208712969882107, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.67968830682328818, intercept_m: 0.0084694288641172424, angle_deg: 34.203488448106768, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.70498987069346453, intercept_m: 0.0085542817293482957, angle_deg: 35.183448939489189, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.72569300954607563, intercept_m: 0.0088588907031870081, angle_deg: 35.968129698329612, r_min_m: 0.0035000000000000001, r_max_m: 0.0094999999999999998, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.67745404754057226, intercept_m: 0.0084503872105501712, angle_deg: 34.115835422198849, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.63147684556854455, intercept_m: 0.008134148529525537, angle_deg: 32.271462239031536, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.65526194680152738, intercept_m: 0.0084892237087936164, angle_deg: 33.235300118019801, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 20, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.95657678164311843, intercept_m: 0.010279014156649934, angle_deg: 43.728616834211692, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
  profile:
    - [0.00050000000000000001, 0.0064029028165546835]
    - [0.0015, 0.0065714821790127343]
    - [0.0025000000000000001, 0.0066871792476894424]
    - [0.0035000000000000001, 0.0063274116052552841]
    - [0.0045000000000000005, 0.0056241397941979776]
    - [0.0054999999999999997, 0.0048884751804951498]
    - [0.0065000000000000006, 0.0042115173185684196]
    - [0.0074999999999999997, 0.0034740349894633463]
    - [0.0085000000000000006, 0.0026533259767530315]
    - [0.0094999999999999998, 0.0017616415212845316]
    - [0.010500000000000001, 0.0010368069440971678]
    - [0.0115, 0.00082261937035976458]
    - [0.012500000000000001, 0.00079683526364186102]
