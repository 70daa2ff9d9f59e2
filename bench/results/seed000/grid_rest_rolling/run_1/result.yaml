ok: true
error: ""
angle_deg: 34.802188417797602
angle_std_deg: 1.6923357556544041
particles: 5018
simulated_time: 0.46200224767279591
wall_time: 448.10313453499998
steps: 310695
warnings:
  - "funnel outlet is only 4.95 particle diameters wide: the flow may arch and stop"
  - "measurement: 49 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 34.802188417797602
  angle_of_repose_std_deg: 1.6923357556544041
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.002
  crop_reduced: 0
  crop_top_m: 0.002
  discharge_end_time_s: 0.31000150817748767
  funnel_outlet_height_m: 0.011053576025175513
  kinetic_energy_per_particle_j: 6.4447926481109085e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0073125835676427081
  pile_radius_m: 0.011477074093613121
  profile_angle_deg: 36.361671317004202
  settle_end_time_s: 0.09200044758817362
  sides_fitted: 23
  simulated_time_s: 0.46200224767279591
  steps: 310695
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 448.10313453499998
measurement:
  mean_deg: 34.802188417797602
  std_deg: 1.6923357556544041
  profile_angle_deg: 36.361671317004202
  d50_m: 0.001
  apex_z_m: 0.0073125835676427081
  pile_height_m: 0.0073125835676427081
  crop_top_m: 0.002
  crop_bottom_m: 0.002
  fit_z_min_m: 0.002
  fit_z_max_m: 0.0053125835676427081
  crop_reduced: false
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 23
  n_sides_skipped: 49
  representative_section: 29
  representative_azimuth_rad: 2.530727415391778
  side_angles_deg: [33.638304279774076, 37.395020190004573, 36.220532535862091, 37.200431371172073, 36.423585031616177, 37.501100698259087, 34.576754131796442, 33.567407799253289, 33.178854831280177, 33.241859467791116, 34.894534666061652, 34.732774033412724, 34.865611372365727, 31.974490478128487, 34.594361786703409, 30.849164614470325, 34.787428165750278, 34.393980985708623, 35.754930993241381, 35.979773669162348, 34.501232366779867, 36.539895860976991, 33.638304279774076]
  warnings:
    - "49 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.66536248425457478, intercept_m: 0.0088660910921480145, angle_deg: 33.638304279774076, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.76442002053923064, intercept_m: 0.0093376295732868608, angle_deg: 37.395020190004573, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.73243982630315674, intercept_m: 0.0090163633278635188, angle_deg: 36.220532535862091, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 17, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.7590531796651987, intercept_m: 0.0091646928909214654, angle_deg: 37.200431371172073, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.73789916252710008, intercept_m: 0.0090810227315416357, angle_deg: 36.423585031616177, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 4, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.76735751038320799, intercept_m: 0.0087895020368397529, angle_deg: 37.501100698259087, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.68925516245695073, intercept_m: 0.0084489667129801008, angle_deg: 34.576754131796442, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.66357877910637231, intercept_m: 0.0084729744133141133, angle_deg: 33.567407799253289, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.65385470394999168, intercept_m: 0.0084628342464294227, angle_deg: 33.178854831280177, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.65542559636876463, intercept_m: 0.008523056928947819, angle_deg: 33.241859467791116, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 3, iterations: 23, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.69746786252123982, intercept_m: 0.0088437265444559921, angle_deg: 34.894534666061652, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 21, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.69327943835960704, intercept_m: 0.008737298771646182, angle_deg: 34.732774033412724, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.6967177508697473, intercept_m: 0.0088029313377593794, angle_deg: 34.865611372365727, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.62425045553182923, intercept_m: 0.0083753145701361189, angle_deg: 31.974490478128487, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.68970856538306979, intercept_m: 0.0084917173093966118, angle_deg: 34.594361786703409, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 27, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.5972832479789113, intercept_m: 0.0081741440309299508, angle_deg: 30.849164614470325, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.6946927444160208, intercept_m: 0.0084255721466243456, angle_deg: 34.787428165750278, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.68455999808819179, intercept_m: 0.0086183991164642919, angle_deg: 34.393980985708623, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.72002766056769429, intercept_m: 0.0084312924089864107, angle_deg: 35.754930993241381, r_min_m: 0.0045000000000000005, r_max_m: 0.0085000000000000006, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.72600330572463545, intercept_m: 0.0089304994322327337, angle_deg: 35.979773669162348, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.68731262774674207, intercept_m: 0.0086125683665849526, angle_deg: 34.501232366779867, r_min_m: 0.0045000000000000005, r_max_m: 0.0094999999999999998, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.74103920634263776, intercept_m: 0.0091971560735610806, angle_deg: 36.539895860976991, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.66536248425457478, intercept_m: 0.0088660910921480145, angle_deg: 33.638304279774076, r_min_m: 0.0054999999999999997, r_max_m: 0.0094999999999999998, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
  profile:
    - [0.00050000000000000001, 0.0069994574263405511]
    - [0.0015, 0.0068146355984817037]
    - [0.0025000000000000001, 0.0067538607382844193]
    - [0.0035000000000000001, 0.006216515908701069]
    - [0.0045000000000000005, 0.0058752979965820858]
    - [0.0054999999999999997, 0.004909865243305658]
    - [0.0065000000000000006, 0.0042513988800894683]
    - [0.0074999999999999997, 0.0035244954259655687]
    - [0.0085000000000000006, 0.0026705169893177102]
    - [0.0094999999999999998, 0.0020146184865290134]
    - [0.010500000000000001, 0.0012303641458826654]
    - [0.0115, 0.00090029869397772295]
    - [0.012500000000000001, 0.00079989925934140346]
    - [0.0135, 0.00072915726955842368]
