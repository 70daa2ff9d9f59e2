ok: true
error: ""
angle_deg: 19.808579014504485
angle_std_deg: 2.8772031326602421
particles: 5051
simulated_time: 0.27200132330366061
wall_time: 130.29637691799999
steps: 182920
warnings:
  - "measurement: pile height 0.00511 m = 5.11 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.7 d50 + bottom 1.7 d50"
  - "measurement: 39 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 2 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 19.808579014504485
  angle_of_repose_std_deg: 2.8772031326602421
  clumps_fjs1_elongated: 244
  clumps_fjs1_flat: 259
  clumps_fjs1_general: 253
  clumps_fjs1_sphere_like: 244
  crop_bottom_m: 0.0017033162756754372
  crop_reduced: 1
  crop_top_m: 0.0017033162756754372
  discharge_end_time_s: 0.13200064219176347
  funnel_outlet_height_m: 0.0060000048650843798
  kinetic_energy_per_particle_j: 9.0285591426457136e-12
  particles_in_funnel: 0
  particles_in_pile: 5051
  particles_lost: 0
  pile_height_m: 0.0051099488270263107
  pile_radius_m: 0.014847957446643505
  profile_angle_deg: 20.851735649655861
  settle_end_time_s: 0.080000389207077069
  sides_fitted: 33
  simulated_time_s: 0.27200132330366061
  steps: 182920
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 130.29637691799999
measurement:
  mean_deg: 19.808579014504485
  std_deg: 2.8772031326602421
  profile_angle_deg: 20.851735649655861
  d50_m: 0.001
  apex_z_m: 0.0051099488270263107
  pile_height_m: 0.0051099488270263107
  crop_top_m: 0.0017033162756754372
  crop_bottom_m: 0.0017033162756754372
  fit_z_min_m: 0.0017033162756754372
  fit_z_max_m: 0.0034066325513508735
  crop_reduced: true
  n_particles: 5051
  n_particles_above_plate: 5051
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 33
  n_sides_skipped: 39
  representative_section: 32
  representative_azimuth_rad: 2.7925268031909272
  side_angles_deg: [17.413657312932575, 20.183773218654768, 21.584604683473835, 23.83777783305726, 21.555651785696856, 25.044182641295436, 20.924843977094952, 16.179770244889891, 16.321676578495019, 18.403272520991568, 20.178412078133942, 23.214033617101197, 22.023705092421039, 18.389149888058544, 25.077669945926793, 20.990907715507102, 15.325400147945684, 21.192300107240129, 15.292933329830658, 19.195681333913392, 15.368231259111269, 20.365926052406472, 16.726369638629723, 23.254226315425221, 16.726369638629723, 17.826306403822802, 20.350408060020854, 19.348985716723238, 19.454647585572118, 19.399527918164392, 22.762491732311489, 16.302648710611226, 23.467564394558764]
  warnings:
    - pile height 0.00511 m = 5.11 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.7 d50 + bottom 1.7 d50
    - "39 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 2 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.31364279796405836, intercept_m: 0.0051964474385433161, angle_deg: 17.413657312932575, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.36760684440989805, intercept_m: 0.0057024935574407397, angle_deg: 20.183773218654768, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.3956172219131539, intercept_m: 0.0060756758663183651, angle_deg: 21.584604683473835, r_min_m: 0.0035000000000000001, r_max_m: 0.0135, n_points: 11, n_inliers: 8, iterations: 50, converged: false}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.44184038979014578, intercept_m: 0.0062260089337995757, angle_deg: 23.83777783305726, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.39503292560514236, intercept_m: 0.0056179635650303768, angle_deg: 21.555651785696856, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 26, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.4672468058557806, intercept_m: 0.0064936703846202254, angle_deg: 25.044182641295436, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.38235978749718119, intercept_m: 0.0056029197618000272, angle_deg: 20.924843977094952, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 6, iterations: 22, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.29014401848582322, intercept_m: 0.0050207311927023372, angle_deg: 16.179770244889891, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 4, iterations: 24, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.29283118791486384, intercept_m: 0.0050179546654895157, angle_deg: 16.321676578495019, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.33271916227171661, intercept_m: 0.0054210539868982258, angle_deg: 18.403272520991568, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.36750063400694749, intercept_m: 0.0054982291132275769, angle_deg: 20.178412078133942, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.42889050450050747, intercept_m: 0.0058935770278011057, angle_deg: 23.214033617101197, r_min_m: 0.0045000000000000005, r_max_m: 0.010500000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.40450757467167636, intercept_m: 0.0057150969816228527, angle_deg: 22.023705092421039, r_min_m: 0.0054999999999999997, r_max_m: 0.010500000000000001, n_points: 6, n_inliers: 5, iterations: 50, converged: false}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.33244541172054659, intercept_m: 0.0054490133219485728, angle_deg: 18.389149888058544, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.46795906404327009, intercept_m: 0.0067972282086080455, angle_deg: 25.077669945926793, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.38368197255405262, intercept_m: 0.005977921698693052, angle_deg: 20.990907715507102, r_min_m: 0.0054999999999999997, r_max_m: 0.012500000000000001, n_points: 8, n_inliers: 8, iterations: 19, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.2740455949154349, intercept_m: 0.004993671169671361, angle_deg: 15.325400147945684, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 4, iterations: 15, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.38771983891603251, intercept_m: 0.006093813569909191, angle_deg: 21.192300107240129, r_min_m: 0.0045000000000000005, r_max_m: 0.012500000000000001, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.27343648037438234, intercept_m: 0.0049841498114599368, angle_deg: 15.292933329830658, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 4, iterations: 9, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.34815233065936013, intercept_m: 0.0056161082534526442, angle_deg: 19.195681333913392, r_min_m: 0.0025000000000000001, r_max_m: 0.0135, n_points: 12, n_inliers: 12, iterations: 9, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.27484944494135521, intercept_m: 0.0049649294692841652, angle_deg: 15.368231259111269, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.3712198617763115, intercept_m: 0.0058861241725907494, angle_deg: 20.365926052406472, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.30051610944850077, intercept_m: 0.0051964982819483925, angle_deg: 16.726369638629723, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.42972128744262889, intercept_m: 0.006265997618951376, angle_deg: 23.254226315425221, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.30051610944850077, intercept_m: 0.0051964982819483925, angle_deg: 16.726369638629723, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.32157141227517477, intercept_m: 0.0052652021165723569, angle_deg: 17.826306403822802, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 4, iterations: 12, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.37091172979430787, intercept_m: 0.005585055148385653, angle_deg: 20.350408060020854, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 4, iterations: 17, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.35115511890465173, intercept_m: 0.0054031252734451553, angle_deg: 19.348985716723238, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.35322801280498994, intercept_m: 0.0055340060359347562, angle_deg: 19.454647585572118, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 6, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.3521463291385819, intercept_m: 0.0055270860876453706, angle_deg: 19.399527918164392, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 7, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.41959118438905485, intercept_m: 0.0063143200619471002, angle_deg: 22.762491732311489, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 22, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.29247064650046023, intercept_m: 0.0051366022933946199, angle_deg: 16.302648710611226, r_min_m: 0.0065000000000000006, r_max_m: 0.0115, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.43413940301276455, intercept_m: 0.0062475293873848125, angle_deg: 23.467564394558764, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 18, converged: true}
  profile:
    - [0.00050000000000000001, 0.0044001199189873698]
    - [0.0015, 0.0045582614402885722]
    - [0.0025000000000000001, 0.0045274215271245647]
    - [0.0035000000000000001, 0.0045063418703009169]
    - [0.0045000000000000005, 0.0044641810454832224]
    - [0.0054999999999999997, 0.0041722251282010443]
    - [0.0065000000000000006, 0.003285635336441774]
    - [0.0074999999999999997, 0.0029677581523639683]
    - [0.0085000000000000006, 0.0024678585853685868]
    - [0.0094999999999999998, 0.0020855514024252387]
    - [0.010500000000000001, 0.0018219086426060497]
    - [0.0115, 0.0013678567046886381]
    - [0.012500000000000001, 0.0010898035554787748]
    - [0.0135, 0.0008607105003459024]
    - [0.014500000000000001, 0.00075482681184532729]
    - [0.0155, 0.00077184044964844802]
