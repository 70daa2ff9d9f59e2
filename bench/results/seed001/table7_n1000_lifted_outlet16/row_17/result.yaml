ok: true
error: ""
angle_deg: 38.074302116748811
angle_std_deg: 10.488433310622547
particles: 1000
simulated_time: 0.39737169156729035
wall_time: 37.599232456999999
steps: 58108
warnings:
  - "measurement: 37 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 38.074302116748811
  angle_of_repose_std_deg: 10.488433310622547
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.26358323259746796
  funnel_outlet_height_m: 0.01428689708544882
  kinetic_energy_per_particle_j: 8.6387931294862307e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.0093725164020418868
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.01328522283534087
  profile_angle_deg: 42.870881357035273
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 35
  simulated_time_s: 0.39737169156729035
  steps: 58108
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 37.599232456999999
measurement:
  mean_deg: 38.074302116748811
  std_deg: 10.488433310622547
  profile_angle_deg: 42.870881357035273
  d50_m: 0.0015
  apex_z_m: 0.0093725164020418868
  pile_height_m: 0.0093725164020418868
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0063725164020418867
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 35
  n_sides_skipped: 37
  representative_section: 28
  representative_azimuth_rad: 2.4434609527920612
  side_angles_deg: [25.39734804314368, 25.572420172319536, 28.649034277554733, 31.040672738955553, 31.316211230733902, 37.270867398942706, 26.401731985603934, 44.933179133389821, 42.380360487546, 54.296235031886773, 48.178986766083973, 42.515346013663645, 40.06353103842239, 40.173440299367542, 39.35850703180823, 43.206368414012246, 51.427166912348234, 50.420231187883736, 38.002074367293488, 52.205404944552768, 30.968522955697196, 57.417012096847387, 22.571124099555821, 34.4422142516799, 47.168214162797199, 18.381806052399018, 46.81583665175426, 45.045504488063379, 34.480712735427467, 36.733876156547019, 56.049577202827798, 29.71565627024885, 28.626006722457323, 27.630215766924124, 23.745176997468608]
  warnings:
    - "37 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.47477819100174279, intercept_m: 0.0094208558986967356, angle_deg: 25.39734804314368, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.47852800036342119, intercept_m: 0.0095259496187506277, angle_deg: 25.572420172319536, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.54632842745092569, intercept_m: 0.010214072722345582, angle_deg: 28.649034277554733, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 12, n_inliers: 12, iterations: 16, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.60182719267590734, intercept_m: 0.010580182739764285, angle_deg: 31.040672738955553, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.60839713200751344, intercept_m: 0.010518944199358449, angle_deg: 31.316211230733902, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 10, iterations: 17, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.76099263001199136, intercept_m: 0.012472685954154333, angle_deg: 37.270867398942706, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.49644198931428107, intercept_m: 0.0097613814649330187, angle_deg: 26.401731985603934, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.99767022776416936, intercept_m: 0.015876960116008632, angle_deg: 44.933179133389821, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.91249709833870907, intercept_m: 0.014841887304916137, angle_deg: 42.380360487546, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.3914543033692983, intercept_m: 0.020801860871149255, angle_deg: 54.296235031886773, r_min_m: 0.010125, r_max_m: 0.013875, n_points: 6, n_inliers: 5, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.1176139536755922, intercept_m: 0.01727186852774866, angle_deg: 48.178986766083973, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.9168240274564543, intercept_m: 0.015151236096441948, angle_deg: 42.515346013663645, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.84099092859223101, intercept_m: 0.014407412298946478, angle_deg: 40.06353103842239, r_min_m: 0.0093749999999999997, r_max_m: 0.015375, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.84427123572283791, intercept_m: 0.014527701764716841, angle_deg: 40.173440299367542, r_min_m: 0.010125, r_max_m: 0.015375, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.82019717263718406, intercept_m: 0.014180533945171441, angle_deg: 39.35850703180823, r_min_m: 0.010125, r_max_m: 0.015375, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.93927169359948293, intercept_m: 0.015553562531618494, angle_deg: 43.206368414012246, r_min_m: 0.010125, r_max_m: 0.013875, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.2538972808420745, intercept_m: 0.018742024030382973, angle_deg: 51.427166912348234, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.2096617658882838, intercept_m: 0.0185972751034061, angle_deg: 50.420231187883736, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 4, iterations: 21, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.7813439322076231, intercept_m: 0.013886272744280777, angle_deg: 38.002074367293488, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.2894433812127488, intercept_m: 0.019293354229350995, angle_deg: 52.205404944552768, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.60011314375636193, intercept_m: 0.012016616787606661, angle_deg: 30.968522955697196, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.5646797811529478, intercept_m: 0.021990140845667683, angle_deg: 57.417012096847387, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.41566864295400963, intercept_m: 0.0098730134857323102, angle_deg: 22.571124099555821, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.6857970406262246, intercept_m: 0.012788382998002472, angle_deg: 34.4422142516799, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.0787007549624887, intercept_m: 0.017409434568505692, angle_deg: 47.168214162797199, r_min_m: 0.010125, r_max_m: 0.013125, n_points: 5, n_inliers: 3, iterations: 23, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.33230307787608043, intercept_m: 0.0093243046532801334, angle_deg: 18.381806052399018, r_min_m: 0.00037500000000000001, r_max_m: 0.011625, n_points: 16, n_inliers: 15, iterations: 14, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.0654818537804176, intercept_m: 0.016952510522862813, angle_deg: 46.81583665175426, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 49, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.001589669136735, intercept_m: 0.0158974503422432, angle_deg: 45.045504488063379, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.68678543981298967, intercept_m: 0.012986394534593841, angle_deg: 34.480712735427467, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.74629717529630757, intercept_m: 0.013254742302363813, angle_deg: 36.733876156547019, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.4853316951556199, intercept_m: 0.020837356310170137, angle_deg: 56.049577202827798, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.57075214116010908, intercept_m: 0.011513095473942973, angle_deg: 29.71565627024885, r_min_m: 0.0093749999999999997, r_max_m: 0.014625000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.54580667634149926, intercept_m: 0.010808874539930404, angle_deg: 28.626006722457323, r_min_m: 0.0086250000000000007, r_max_m: 0.015375, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.52345904832916335, intercept_m: 0.010510920432075152, angle_deg: 27.630215766924124, r_min_m: 0.0078750000000000001, r_max_m: 0.015375, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.43991005983858428, intercept_m: 0.0092749756512034223, angle_deg: 23.745176997468608, r_min_m: 0.0071250000000000003, r_max_m: 0.015375, n_points: 12, n_inliers: 12, iterations: 9, converged: true}
  profile:
    - [0.00037500000000000001, 0.0074934193693580514]
    - [0.0011250000000000001, 0.0076423461071498432]
    - [0.0018749999999999999, 0.0075217229830848104]
    - [0.0026250000000000002, 0.0074048022985214994]
    - [0.003375, 0.0076580614364873678]
    - [0.0041250000000000002, 0.007980304435928242]
    - [0.004875, 0.0078151648511895471]
    - [0.0056249999999999998, 0.0078022086124951368]
    - [0.0063750000000000005, 0.0077284778729516728]
    - [0.0071250000000000003, 0.0072794206990951932]
    - [0.0078750000000000001, 0.0074558133990640634]
    - [0.0086250000000000007, 0.0071223420175738133]
    - [0.0093749999999999997, 0.0066315290324085088]
    - [0.010125, 0.0060112513879447046]
    - [0.010875000000000001, 0.0056075215665210357]
    - [0.011625, 0.0045190579660465101]
    - [0.012375000000000001, 0.0035453606491405217]
    - [0.013125, 0.003247736680691087]
    - [0.013875, 0.0026986293138351238]
