ok: true
error: ""
angle_deg: 35.16875595377963
angle_std_deg: 2.6592180412440296
particles: 11375
simulated_time: 4.0000041185352817
wall_time: 1820.4480362070001
steps: 584924
warnings:
  - funnel cylinder extended from 0.02 m to 0.04176 m to hold 19514 particles
  - max_time 4 s reached in phase 'discharge' before the kinetic-energy criterion (KE per particle 5.82481e-09 J, threshold 1e-09 J); the pile is measured as it is
  - "measurement: pile height 0.0234 m = 15.6 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 5.2 d50 + bottom 5.2 d50"
  - "measurement: 2 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 35.16875595377963
  angle_of_repose_std_deg: 2.6592180412440296
  crop_bottom_m: 0.0077994018553742316
  crop_reduced: 1
  crop_top_m: 0.0077994018553742316
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 5.8248102250836763e-09
  particles_in_flight: 364
  particles_in_funnel: 7763
  particles_in_pile: 11375
  particles_lost: 12
  pile_height_m: 0.023398205566122692
  pile_mass_kg: 0.058293724308927979
  pile_radius_m: 0.033570826690299718
  profile_angle_deg: 34.838987251635345
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 4.0000041185352817
  steps: 584924
  terminated_on_ke: 0
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 1820.4480362070001
measurement:
  mean_deg: 35.16875595377963
  std_deg: 2.6592180412440296
  profile_angle_deg: 34.838987251635345
  d50_m: 0.0015
  apex_z_m: 0.023398205566122692
  pile_height_m: 0.023398205566122692
  crop_top_m: 0.0077994018553742316
  crop_bottom_m: 0.0077994018553742316
  fit_z_min_m: 0.0077994018553742316
  fit_z_max_m: 0.015598803710748461
  crop_reduced: true
  n_particles: 11375
  n_particles_above_plate: 11375
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 13
  representative_azimuth_rad: 1.1344640137963142
  side_angles_deg: [36.313676577804166, 33.641732778112591, 35.902151378325534, 34.349066593137401, 36.194511526820939, 32.620221548696513, 32.754320689846658, 34.793913751541218, 33.380367526930655, 35.283692559165218, 34.429889847119043, 34.900487317002806, 35.485930849073362, 34.719267606007513, 34.393890083566525, 36.999210868390499, 33.67720138047806, 37.108446975831953, 32.101144161369774, 37.370354843449547, 30.628945866416789, 38.3548711943751, 32.03968746985133, 40.299910076606515, 33.126943404773669, 34.054530748822863, 33.76012002419322, 36.535134916931149, 33.333091254512325, 36.093126032923216, 35.075110535415433, 36.421342568216431, 37.534075690524766, 33.876853759151636, 38.192687287766411, 31.675195395088817, 39.64504529328385, 31.493815630545051, 35.034668879737517, 30.276641112840004, 36.869444359506389, 29.589902045737258, 35.890101332676323, 30.950118137995347, 37.317826978917623, 31.667297104469007, 36.890790220171503, 32.034378298428798, 38.12640507761045, 40.647783853469718, 38.718178737490085, 34.631897876444192, 34.881502516749201, 35.750234697484423, 36.783236518469444, 35.430696210424401, 37.821213110347323, 37.931934780380111, 35.649402392216132, 33.841604692601976, 41.379806323535057, 35.670479655817211, 33.093451754566935, 35.124438976289909, 33.176209994859398, 35.098702564359883, 30.88263567051321, 37.523559022649735, 32.650308604982541, 42.063635857505446, 32.975997226385168, 37.215978074433657]
  warnings:
    - pile height 0.0234 m = 15.6 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 5.2 d50 + bottom 5.2 d50
    - 2 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.73494059660557953, intercept_m: 0.027356588492938847, angle_deg: 36.313676577804166, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.66544881725065208, intercept_m: 0.025722981525079167, angle_deg: 33.641732778112591, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.72393650236287288, intercept_m: 0.026937269553491607, angle_deg: 35.902151378325534, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.68340935630701105, intercept_m: 0.026079558099552196, angle_deg: 34.349066593137401, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 31, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.73174226779635831, intercept_m: 0.027104029954836826, angle_deg: 36.194511526820939, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 15, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.64002407292432584, intercept_m: 0.025290486097712884, angle_deg: 32.620221548696513, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.64332822924321076, intercept_m: 0.025275703618670195, angle_deg: 32.754320689846658, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 32, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.69486058003822881, intercept_m: 0.026506880049497306, angle_deg: 34.793913751541218, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 29, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.65888699171644316, intercept_m: 0.025734622196083384, angle_deg: 33.380367526930655, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 43, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.70761224974280879, intercept_m: 0.026737996213075689, angle_deg: 35.283692559165218, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.68548081984307141, intercept_m: 0.026270666777938854, angle_deg: 34.429889847119043, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.69762230718180651, intercept_m: 0.026181850174348442, angle_deg: 34.900487317002806, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.71292264558510576, intercept_m: 0.026925898940399099, angle_deg: 35.485930849073362, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.69293046256067425, intercept_m: 0.025999134221377385, angle_deg: 34.719267606007513, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.68455766806009166, intercept_m: 0.026263566619839966, angle_deg: 34.393890083566525, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.75353245650205447, intercept_m: 0.027514414734775047, angle_deg: 36.999210868390499, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 18, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.66634235567715372, intercept_m: 0.025606998925870227, angle_deg: 33.67720138047806, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 21, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.75652583912239357, intercept_m: 0.027643203680700827, angle_deg: 37.108446975831953, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 21, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.62732664520885728, intercept_m: 0.024929788821999411, angle_deg: 32.101144161369774, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.76373820082605803, intercept_m: 0.027981952658573915, angle_deg: 37.370354843449547, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.5920804508766222, intercept_m: 0.024421018225598983, angle_deg: 30.628945866416789, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.79130858822131933, intercept_m: 0.028816706829403668, angle_deg: 38.3548711943751, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 14, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.62583290999538399, intercept_m: 0.024832332387974276, angle_deg: 32.03968746985133, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.84805897462439306, intercept_m: 0.029975055862897355, angle_deg: 40.299910076606515, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.65256209468375492, intercept_m: 0.025408506817242878, angle_deg: 33.126943404773669, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 13, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.67589415368228578, intercept_m: 0.026047629562158319, angle_deg: 34.054530748822863, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.66843415351762758, intercept_m: 0.025657468566479467, angle_deg: 33.76012002419322, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.74091048987238939, intercept_m: 0.027621658760218687, angle_deg: 36.535134916931149, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.65770429390568963, intercept_m: 0.025716122405135804, angle_deg: 33.333091254512325, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.72902878902648593, intercept_m: 0.027080662236648283, angle_deg: 36.093126032923216, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.70216299519175329, intercept_m: 0.026985635745020713, angle_deg: 35.075110535415433, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 38, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.73783871524970401, intercept_m: 0.02784114786416457, angle_deg: 36.421342568216431, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.76827232575430848, intercept_m: 0.028358876829864266, angle_deg: 37.534075690524766, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.67138587902270275, intercept_m: 0.026658101583637975, angle_deg: 33.876853759151636, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 7, iterations: 21, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.78671575852891407, intercept_m: 0.028999452120064374, angle_deg: 38.192687287766411, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.61701468958758143, intercept_m: 0.025524731785124478, angle_deg: 31.675195395088817, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.82859704768384601, intercept_m: 0.029717442420089293, angle_deg: 39.64504529328385, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 18, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.61265232710032158, intercept_m: 0.025469313255363894, angle_deg: 31.493815630545051, r_min_m: 0.01575, r_max_m: 0.029250000000000002, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.70110967466630392, intercept_m: 0.02627503028369875, angle_deg: 35.034668879737517, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.58380604662678426, intercept_m: 0.024605452554425502, angle_deg: 30.276641112840004, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 7, iterations: 45, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.74998763860608675, intercept_m: 0.027717118891207988, angle_deg: 36.869444359506389, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.5678459698882149, intercept_m: 0.024213643451328794, angle_deg: 29.589902045737258, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 7, iterations: 21, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.72361601650565355, intercept_m: 0.026987498296803452, angle_deg: 35.890101332676323, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 16, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.59967631878370453, intercept_m: 0.02494003654574381, angle_deg: 30.950118137995347, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.7622876752838571, intercept_m: 0.027510358595578967, angle_deg: 37.317826978917623, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.61682437367191156, intercept_m: 0.025721263273681585, angle_deg: 31.667297104469007, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.75056991246677118, intercept_m: 0.027284106784825631, angle_deg: 36.890790220171503, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.62570396211467139, intercept_m: 0.026040789314198353, angle_deg: 32.034378298428798, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.7848446227278616, intercept_m: 0.028077007083121958, angle_deg: 38.12640507761045, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.85855134986535431, intercept_m: 0.030914615416546214, angle_deg: 40.647783853469718, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.80167212504887109, intercept_m: 0.028017049209186511, angle_deg: 38.718178737490085, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 50, converged: false}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.6906757740924675, intercept_m: 0.027164334855568996, angle_deg: 34.631897876444192, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.69712981467593971, intercept_m: 0.026453420786814882, angle_deg: 34.881502516749201, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.71990320774090499, intercept_m: 0.027561459453436077, angle_deg: 35.750234697484423, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 7, iterations: 50, converged: false}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.74763936045463164, intercept_m: 0.027677233688651971, angle_deg: 36.783236518469444, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.71146964268822854, intercept_m: 0.027519716116977077, angle_deg: 35.430696210424401, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.77627268474144107, intercept_m: 0.028198910075676233, angle_deg: 37.821213110347323, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.77937429668752978, intercept_m: 0.028569539201070245, angle_deg: 37.931934780380111, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 23, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.71723466617959741, intercept_m: 0.027093387507269199, angle_deg: 35.649402392216132, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.6704937226746509, intercept_m: 0.025850339234292904, angle_deg: 33.841604692601976, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 22, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.88099240152950364, intercept_m: 0.030070699814222564, angle_deg: 41.379806323535057, r_min_m: 0.017250000000000001, r_max_m: 0.024750000000000001, n_points: 6, n_inliers: 5, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.71779192140497672, intercept_m: 0.027055393406567117, angle_deg: 35.670479655817211, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.65172895407691223, intercept_m: 0.02580080701157687, angle_deg: 33.093451754566935, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 27, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.70344919030085384, intercept_m: 0.02694961624231007, angle_deg: 35.124438976289909, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 45, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.65378880976426434, intercept_m: 0.025289586287820659, angle_deg: 33.176209994859398, r_min_m: 0.014250000000000001, r_max_m: 0.02775, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.70277794211960698, intercept_m: 0.026937061762389185, angle_deg: 35.098702564359883, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 20, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.59807610951937995, intercept_m: 0.024112583525401004, angle_deg: 30.88263567051321, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.76798047715567686, intercept_m: 0.028654320786139605, angle_deg: 37.523559022649735, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 18, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.64076454464406984, intercept_m: 0.024809927302314797, angle_deg: 32.650308604982541, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 36, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.90241715222612562, intercept_m: 0.030963560714137247, angle_deg: 42.063635857505446, r_min_m: 0.017250000000000001, r_max_m: 0.024750000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.6488121533679071, intercept_m: 0.024891009016680146, angle_deg: 32.975997226385168, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 14, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.75948094533097199, intercept_m: 0.027950586640290001, angle_deg: 37.215978074433657, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 15, converged: true}
  profile:
    - [0.00075000000000000002, 0.020854692117258211]
    - [0.0022500000000000003, 0.020957118101295209]
    - [0.0037499999999999999, 0.021398836281089833]
    - [0.0052500000000000003, 0.020518201785880767]
    - [0.0067499999999999999, 0.020122914712192637]
    - [0.0082500000000000004, 0.01956695407517349]
    - [0.00975, 0.018993056427266758]
    - [0.01125, 0.01852365358034698]
    - [0.012750000000000001, 0.017506473525648953]
    - [0.014250000000000001, 0.016671197309979003]
    - [0.01575, 0.01566836986372137]
    - [0.017250000000000001, 0.014533022772674851]
    - [0.018749999999999999, 0.013488787516517619]
    - [0.020250000000000001, 0.012688235911716875]
    - [0.021750000000000002, 0.011334451334083558]
    - [0.02325, 0.010268953394321108]
    - [0.024750000000000001, 0.0093094629708474468]
    - [0.026249999999999999, 0.0084493363878840617]
    - [0.02775, 0.0071467588199174946]
    - [0.029250000000000002, 0.0060766987221888202]
    - [0.03075, 0.0050630357992060152]
    - [0.032250000000000001, 0.0038936915420003403]
    - [0.033750000000000002, 0.0027580239986328744]
    - [0.035250000000000004, 0.0019004198134913337]
    - [0.036749999999999998, 0.001520975693542739]
    - [0.038249999999999999, 0.0014999173703473224]
