ok: true
error: ""
angle_deg: 43.00105102898862
angle_std_deg: 3.8392339031624578
particles: 11498
simulated_time: 4.0000041185352817
wall_time: 2852.1588561449998
steps: 584924
warnings:
  - funnel cylinder extended from 0.02 m to 0.04176 m to hold 19514 particles
  - max_time 4 s reached in phase 'discharge' before the kinetic-energy criterion (KE per particle 3.2283e-09 J, threshold 1e-09 J); the pile is measured as it is
  - "measurement: pile height 0.02857 m = 19 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.35 d50 + bottom 6.35 d50"
  - "measurement: 3 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 43.00105102898862
  angle_of_repose_std_deg: 3.8392339031624578
  crop_bottom_m: 0.0095235792389913778
  crop_reduced: 1
  crop_top_m: 0.0095235792389913778
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 3.2283045855307916e-09
  particles_in_flight: 249
  particles_in_funnel: 7751
  particles_in_pile: 11498
  particles_lost: 16
  pile_height_m: 0.028570737716974132
  pile_mass_kg: 0.058924065239916883
  pile_radius_m: 0.02941925441280031
  profile_angle_deg: 43.25752234946453
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 4.0000041185352817
  steps: 584924
  terminated_on_ke: 0
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 2852.1588561449998
measurement:
  mean_deg: 43.00105102898862
  std_deg: 3.8392339031624578
  profile_angle_deg: 43.25752234946453
  d50_m: 0.0015
  apex_z_m: 0.028570737716974132
  pile_height_m: 0.028570737716974132
  crop_top_m: 0.0095235792389913778
  crop_bottom_m: 0.0095235792389913778
  fit_z_min_m: 0.0095235792389913778
  fit_z_max_m: 0.019047158477982752
  crop_reduced: true
  n_particles: 11498
  n_particles_above_plate: 11498
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 10
  representative_azimuth_rad: 0.87266462599716477
  side_angles_deg: [41.845572130057135, 39.10011732461556, 43.212212749488486, 39.452394445287204, 43.389064940203582, 41.541507464372778, 46.830939614348736, 43.932658233246535, 49.410762862692899, 52.771229793102599, 50.5054470130423, 43.215229612169466, 49.223262893286289, 39.931188022389783, 43.800182808690373, 40.339556264110229, 43.280470315350541, 43.253579034509293, 41.179283465770666, 46.537714109410246, 40.193503852209048, 45.641189353269226, 37.325778509830499, 43.906821640089703, 36.646434061929035, 42.409678362351968, 38.722434836493179, 43.330558290479509, 40.158084705976592, 40.483420264030507, 41.129705640793304, 40.265931698016537, 43.75270390219071, 41.559035810661911, 44.37601550441839, 42.746954029683991, 40.809702787111277, 44.661441510196383, 39.990601470926933, 47.783198685419556, 40.1363833710991, 44.332855175768998, 39.845469616797139, 43.71440385860398, 36.723026901165035, 44.999260396483244, 37.190976744445287, 49.839378030923385, 37.784603631001033, 44.577560022178908, 38.383948785988373, 44.47410189928889, 40.173583906613374, 46.502741504332036, 36.79319557268299, 44.216299595088508, 42.552423641808531, 51.179690159951718, 44.259142609259698, 46.723186708477272, 45.590152788414613, 48.435665434707346, 44.021968224453445, 47.497980786962252, 38.771331198687967, 46.342505012887521, 38.512711604513605, 49.129253178326067, 38.103656580981536, 45.734362633577305, 36.62891643731249, 44.259370062175762]
  warnings:
    - pile height 0.02857 m = 19 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.35 d50 + bottom 6.35 d50
    - 3 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.89553543979090044, intercept_m: 0.031565444549771789, angle_deg: 41.845572130057135, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.81268135555395304, intercept_m: 0.030226235262138523, angle_deg: 39.10011732461556, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 7, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.93946370504270094, intercept_m: 0.032620035955359408, angle_deg: 43.212212749488486, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.82294186297773164, intercept_m: 0.030179510047113677, angle_deg: 39.452394445287204, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.94529153151422407, intercept_m: 0.03285044330100767, angle_deg: 43.389064940203582, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 5, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.88601758378092121, intercept_m: 0.030811132377725588, angle_deg: 41.541507464372778, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.0660448565980472, intercept_m: 0.035432998853784099, angle_deg: 46.830939614348736, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 5, iterations: 50, converged: false}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.96341994852120949, intercept_m: 0.032121712269975664, angle_deg: 43.932658233246535, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 5, iterations: 50, converged: false}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.1671636684952398, intercept_m: 0.037194334769887205, angle_deg: 49.410762862692899, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 17, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.3160785753663593, intercept_m: 0.038844650185586554, angle_deg: 52.771229793102599, r_min_m: 0.01575, r_max_m: 0.021750000000000002, n_points: 5, n_inliers: 4, iterations: 8, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.2133320024479473, intercept_m: 0.037955069414452439, angle_deg: 50.5054470130423, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 19, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.93956283630024018, intercept_m: 0.03161939135279182, angle_deg: 43.215229612169466, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 5, iterations: 50, converged: false}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.1594625431071117, intercept_m: 0.036661548849309264, angle_deg: 49.223262893286289, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.83705508821721575, intercept_m: 0.030136578695268132, angle_deg: 39.931188022389783, r_min_m: 0.012750000000000001, r_max_m: 0.024750000000000001, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.95897164673085766, intercept_m: 0.032339426944648558, angle_deg: 43.800182808690373, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.84924928772676855, intercept_m: 0.030526814509773997, angle_deg: 40.339556264110229, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.9417089872059311, intercept_m: 0.031696986152762119, angle_deg: 43.280470315350541, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.94082381761139322, intercept_m: 0.032636101261728286, angle_deg: 43.253579034509293, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.87479535033316658, intercept_m: 0.030770687248191857, angle_deg: 41.179283465770666, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 17, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.055170264276865, intercept_m: 0.035310104372468891, angle_deg: 46.537714109410246, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.84487119082764495, intercept_m: 0.030375176975383816, angle_deg: 40.193503852209048, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.0226359919755714, intercept_m: 0.034672493092783793, angle_deg: 45.641189353269226, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.76250712175450497, intercept_m: 0.028573132612961558, angle_deg: 37.325778509830499, r_min_m: 0.012750000000000001, r_max_m: 0.024750000000000001, n_points: 9, n_inliers: 8, iterations: 20, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.96255084575336169, intercept_m: 0.034051691805821863, angle_deg: 43.906821640089703, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.74392371920810407, intercept_m: 0.028365294963411777, angle_deg: 36.646434061929035, r_min_m: 0.012750000000000001, r_max_m: 0.024750000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.91343529196128992, intercept_m: 0.03286888513306755, angle_deg: 42.409678362351968, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 18, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.80179415528341336, intercept_m: 0.030218379219642166, angle_deg: 38.722434836493179, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.94335980118691831, intercept_m: 0.033451029381134909, angle_deg: 43.330558290479509, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.84381230108431726, intercept_m: 0.031277886885445805, angle_deg: 40.158084705976592, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.85358035535512145, intercept_m: 0.031813410684645098, angle_deg: 40.483420264030507, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.87326902642473714, intercept_m: 0.031781320446550645, angle_deg: 41.129705640793304, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.84703993956840951, intercept_m: 0.031819172489474391, angle_deg: 40.265931698016537, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.95738218543467235, intercept_m: 0.03279212328533565, angle_deg: 43.75270390219071, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.88656382049685445, intercept_m: 0.032561269844698322, angle_deg: 41.559035810661911, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.97845264355505979, intercept_m: 0.033110978055433664, angle_deg: 44.37601550441839, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 5, iterations: 12, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.92429190730059918, intercept_m: 0.033275466755961443, angle_deg: 42.746954029683991, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.86347240905089562, intercept_m: 0.031143787458972352, angle_deg: 40.809702787111277, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.98825136476651232, intercept_m: 0.034065151028945501, angle_deg: 44.661441510196383, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 6, iterations: 17, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.83882013906587094, intercept_m: 0.030909145921122066, angle_deg: 39.990601470926933, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.1021966591575669, intercept_m: 0.036589683814717125, angle_deg: 47.783198685419556, r_min_m: 0.017250000000000001, r_max_m: 0.02325, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.84316406427458113, intercept_m: 0.030739945868917182, angle_deg: 40.1363833710991, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.97697926262743062, intercept_m: 0.034028231137863574, angle_deg: 44.332855175768998, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.83451396302769043, intercept_m: 0.030756166025111359, angle_deg: 39.845469616797139, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 6, iterations: 27, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.95610184355521821, intercept_m: 0.033277725790045537, angle_deg: 43.71440385860398, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.74600239853338735, intercept_m: 0.028867167761935222, angle_deg: 36.723026901165035, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.99997418330020049, intercept_m: 0.034170358805979052, angle_deg: 44.999260396483244, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.75879312290775824, intercept_m: 0.029168688570701352, angle_deg: 37.190976744445287, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.1849912071700883, intercept_m: 0.037509888831114911, angle_deg: 49.839378030923385, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.77524920190442348, intercept_m: 0.029596836038087639, angle_deg: 37.784603631001033, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.98536172527868648, intercept_m: 0.033816477117104525, angle_deg: 44.577560022178908, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.79213420029132831, intercept_m: 0.030091424895955943, angle_deg: 38.383948785988373, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.98180914988474566, intercept_m: 0.033623194903348086, angle_deg: 44.47410189928889, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.84427552871160683, intercept_m: 0.030989358190553883, angle_deg: 40.173583906613374, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.0538811118913753, intercept_m: 0.034511836211895498, angle_deg: 46.502741504332036, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.74791037223392032, intercept_m: 0.029333623207252919, angle_deg: 36.79319557268299, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 17, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.9730111693580743, intercept_m: 0.032664680219644415, angle_deg: 44.216299595088508, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.91801581428712531, intercept_m: 0.032400411005431312, angle_deg: 42.552423641808531, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.242846746237807, intercept_m: 0.037775660257329431, angle_deg: 51.179690159951718, r_min_m: 0.01575, r_max_m: 0.021750000000000002, n_points: 5, n_inliers: 5, iterations: 14, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.97446791560731039, intercept_m: 0.033848089374455582, angle_deg: 44.259142609259698, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 7, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.0620349882694999, intercept_m: 0.034923188402174739, angle_deg: 46.723186708477272, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0208153550474994, intercept_m: 0.034678130600888986, angle_deg: 45.590152788414613, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.1277402625771473, intercept_m: 0.036485710224033761, angle_deg: 48.435665434707346, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.96643002530592292, intercept_m: 0.033825396290510949, angle_deg: 44.021968224453445, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.0912312906137145, intercept_m: 0.035855597825658121, angle_deg: 47.497980786962252, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.80319714831268274, intercept_m: 0.030514910505198029, angle_deg: 38.771331198687967, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.0479956414542773, intercept_m: 0.035075710950736763, angle_deg: 46.342505012887521, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.79579821443367837, intercept_m: 0.030161583006585519, angle_deg: 38.512711604513605, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.1556232776265913, intercept_m: 0.036264690709451493, angle_deg: 49.129253178326067, r_min_m: 0.01575, r_max_m: 0.02325, n_points: 6, n_inliers: 5, iterations: 30, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.78420321962972583, intercept_m: 0.029663446078711495, angle_deg: 38.103656580981536, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.0259683512819771, intercept_m: 0.03356383007572452, angle_deg: 45.734362633577305, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.74344888344618021, intercept_m: 0.029062895672404825, angle_deg: 36.62891643731249, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.97447565511501788, intercept_m: 0.032726684484623243, angle_deg: 44.259370062175762, r_min_m: 0.014250000000000001, r_max_m: 0.02325, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
  profile:
    - [0.00075000000000000002, 0.025453091800048358]
    - [0.0022500000000000003, 0.027118579233555692]
    - [0.0037499999999999999, 0.025186144642779087]
    - [0.0052500000000000003, 0.025234787412443314]
    - [0.0067499999999999999, 0.024262349473294139]
    - [0.0082500000000000004, 0.023349348742242593]
    - [0.00975, 0.022243297367170609]
    - [0.01125, 0.021280737447442036]
    - [0.012750000000000001, 0.020215265647154076]
    - [0.014250000000000001, 0.018996515454658313]
    - [0.01575, 0.017777365216090087]
    - [0.017250000000000001, 0.016700776874750869]
    - [0.018749999999999999, 0.015234805819765709]
    - [0.020250000000000001, 0.013699144885329251]
    - [0.021750000000000002, 0.01225349471468728]
    - [0.02325, 0.010940883851692803]
    - [0.024750000000000001, 0.0094879632368809856]
    - [0.026249999999999999, 0.0079799603844842651]
    - [0.02775, 0.0062746244305818778]
    - [0.029250000000000002, 0.0043216996663253118]
    - [0.03075, 0.0031960360396312945]
    - [0.032250000000000001, 0.0019434558245120053]
    - [0.033750000000000002, 0.0015345369262968029]
