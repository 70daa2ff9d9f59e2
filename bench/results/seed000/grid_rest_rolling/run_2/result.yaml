ok: true
error: ""
angle_deg: 33.584457404192854
angle_std_deg: 1.4466157561970923
particles: 5018
simulated_time: 0.49400240335601869
wall_time: 239.35989325
steps: 332215
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 51 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 33.584457404192854
  angle_of_repose_std_deg: 1.4466157561970923
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.32600158601909907
  funnel_outlet_height_m: 0.011052682500587177
  kinetic_energy_per_particle_j: 9.4371327961359108e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0069516622272854734
  pile_radius_m: 0.010869687086866118
  profile_angle_deg: .nan
  settle_end_time_s: 0.11000053515981845
  sides_fitted: 21
  simulated_time_s: 0.49400240335601869
  steps: 332215
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 239.35989325
measurement:
  mean_deg: 33.584457404192854
  std_deg: 1.4466157561970923
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0069516622272854734
  pile_height_m: 0.0069516622272854734
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0049516622272854733
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 21
  n_sides_skipped: 51
  representative_section: 20
  representative_azimuth_rad: 1.7453292519943295
  side_angles_deg: [33.030832897008246, 32.550255243469977, 33.107292026263373, 32.129841712563291, 35.01339994988539, 31.365766459453898, 31.186008993777232, 31.182599817080661, 36.1081234578539, 34.524528459693023, 34.05658371212165, 33.987350370361106, 33.482363647780709, 35.337446361966038, 34.124264273981396, 33.994402241853166, 32.306979145292857, 34.739715524605941, 35.9229572363, 33.436083258560338, 33.686810698177695]
  warnings:
    - "51 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.65017294434262274, intercept_m: 0.0081245194118923017, angle_deg: 33.030832897008246, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.638304056422904, intercept_m: 0.0081314043160619146, angle_deg: 32.550255243469977, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.65207316862841969, intercept_m: 0.0082913534420653336, angle_deg: 33.107292026263373, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.62802484186292606, intercept_m: 0.0081351394677772505, angle_deg: 32.129841712563291, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.70055613440007525, intercept_m: 0.0085327980835281578, angle_deg: 35.01339994988539, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 15, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.60958279901377366, intercept_m: 0.008197945609854599, angle_deg: 31.365766459453898, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.60528782415116034, intercept_m: 0.0081000349181369023, angle_deg: 31.186008993777232, r_min_m: 0.0025000000000000001, r_max_m: 0.012500000000000001, n_points: 11, n_inliers: 9, iterations: 14, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.60520652600900171, intercept_m: 0.0080997542320449603, angle_deg: 31.182599817080661, r_min_m: 0.0025000000000000001, r_max_m: 0.012500000000000001, n_points: 11, n_inliers: 9, iterations: 14, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.7294297380225766, intercept_m: 0.0090937296488914302, angle_deg: 36.1081234578539, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 21, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.68791146288373228, intercept_m: 0.0088075284538408002, angle_deg: 34.524528459693023, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.67594635468121755, intercept_m: 0.0087486580481800757, angle_deg: 34.05658371212165, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.67418734157894333, intercept_m: 0.0087306917964843252, angle_deg: 33.987350370361106, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.66144298862676965, intercept_m: 0.008510969562566249, angle_deg: 33.482363647780709, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.70902112762133773, intercept_m: 0.0089888881019573492, angle_deg: 35.337446361966038, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.67766869595781143, intercept_m: 0.0086837682780482248, angle_deg: 34.124264273981396, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 6, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.67436637745024408, intercept_m: 0.0085543827840478832, angle_deg: 33.994402241853166, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.63234426016410727, intercept_m: 0.0082896326799395004, angle_deg: 32.306979145292857, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 14, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.6934588353039538, intercept_m: 0.0085757336242836563, angle_deg: 34.739715524605941, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.72449008966623563, intercept_m: 0.0087045903749674025, angle_deg: 35.9229572363, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.66028246921569245, intercept_m: 0.0081952128113695483, angle_deg: 33.436083258560338, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 19, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.66658456413472189, intercept_m: 0.0082873544692397914, angle_deg: 33.686810698177695, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
  profile:
    - [0.00050000000000000001, 0.0065901040304583037]
    - [0.0015, 0.0065565665487893133]
    - [0.0025000000000000001, 0.006528905791448731]
    - [0.0035000000000000001, 0.006230055512472161]
    - [0.0045000000000000005, 0.0057873827663876953]
    - [0.0054999999999999997, 0.005063847761677987]
    - [0.0065000000000000006, 0.0041247881776496787]
    - [0.0074999999999999997, 0.0033525300953890793]
    - [0.0085000000000000006, 0.0027016806121439021]
    - [0.0094999999999999998, 0.0021022579445461056]
    - [0.010500000000000001, 0.0011913608967543477]
    - [0.0115, 0.00079318970608546172]
    - [0.012500000000000001, 0.00084198902649152481]
