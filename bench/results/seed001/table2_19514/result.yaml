ok: true
error: ""
angle_deg: 34.503468257810908
angle_std_deg: 2.6320018453185399
particles: 11436
simulated_time: 4.0000041185352817
wall_time: 2112.806517811
steps: 584924
warnings:
  - funnel cylinder extended from 0.02 m to 0.04176 m to hold 19514 particles
  - max_time 4 s reached in phase 'discharge' before the kinetic-energy criterion (KE per particle 5.82481e-09 J, threshold 1e-09 J); the pile is measured as it is
  - "measurement: pile height 0.02897 m = 19.3 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.44 d50 + bottom 6.44 d50"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 34.503468257810908
  angle_of_repose_std_deg: 2.6320018453185399
  crop_bottom_m: 0.0096573569902551233
  crop_reduced: 1
  crop_top_m: 0.0096573569902551233
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 5.8248102250836763e-09
  particles_in_flight: 303
  particles_in_funnel: 7763
  particles_in_pile: 11436
  particles_lost: 12
  pile_height_m: 0.028972070970765366
  pile_mass_kg: 0.058606332412914346
  pile_radius_m: 0.033556418472343176
  profile_angle_deg: 34.431920373965774
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 4.0000041185352817
  steps: 584924
  terminated_on_ke: 0
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 2112.806517811
measurement:
  mean_deg: 34.503468257810908
  std_deg: 2.6320018453185399
  profile_angle_deg: 34.431920373965774
  d50_m: 0.0015
  apex_z_m: 0.028972070970765366
  pile_height_m: 0.028972070970765366
  crop_top_m: 0.0096573569902551233
  crop_bottom_m: 0.0096573569902551233
  fit_z_min_m: 0.0096573569902551233
  fit_z_max_m: 0.019314713980510243
  crop_reduced: true
  n_particles: 11436
  n_particles_above_plate: 11436
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 10
  representative_azimuth_rad: 0.87266462599716477
  side_angles_deg: [35.657878542606063, 37.023865249299362, 35.822092934008438, 38.763312509154183, 36.165561833116179, 38.214885611587952, 36.691738596975057, 38.14509726496982, 36.556407377022069, 38.229021001411638, 36.467955879379531, 34.90405905318412, 33.46973277569429, 36.822680736125982, 35.212361609586132, 34.727854240366945, 35.704014469341736, 36.152997387914681, 35.91088204410552, 40.079332134851953, 33.386083622629528, 35.041463082829132, 33.299292876514187, 33.888231556107613, 33.936640094318726, 32.669201346728343, 34.813040464600064, 32.589069453695785, 34.84170010644484, 32.053203319385808, 33.089646016752617, 30.123260498331462, 32.720367116962457, 29.609857191121495, 32.148652336364158, 28.713161308506898, 32.573293632652287, 29.253799946218635, 32.976504900453861, 30.604643302445915, 32.769003604276207, 32.503630129222167, 34.207138208365812, 30.008274053191244, 36.922520308419088, 28.74700839277757, 36.524835491692258, 28.669819919793724, 32.952358596844569, 32.775253642593675, 36.934093785727036, 32.834625729614409, 33.431085527612751, 32.973485506108133, 33.110275928041048, 33.931415630871172, 32.61272746502371, 35.007936009501726, 34.349111183542632, 38.257911601210701, 35.170658211685215, 36.129476440941183, 35.650175594954327, 34.263845715958446, 39.257522169240481, 35.340539780954735, 36.324890751369558, 34.637252158388819, 38.884825624609, 35.595883462024922, 38.17728152184246, 36.242008992221052]
  warnings:
    - pile height 0.02897 m = 19.3 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.44 d50 + bottom 6.44 d50
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.71745872912495667, intercept_m: 0.027081413503685318, angle_deg: 35.657878542606063, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 9, iterations: 17, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.75420730469448727, intercept_m: 0.027504436254381356, angle_deg: 37.023865249299362, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 19, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.72180907553657392, intercept_m: 0.027002449982691017, angle_deg: 35.822092934008438, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.80296693468454117, intercept_m: 0.028574067996446736, angle_deg: 38.763312509154183, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.73096674316475263, intercept_m: 0.027213544123183279, angle_deg: 36.165561833116179, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 11, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.78734317484051908, intercept_m: 0.028332135432649699, angle_deg: 38.214885611587952, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.74515275425536798, intercept_m: 0.027369514721739305, angle_deg: 36.691738596975057, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.78537195578274432, intercept_m: 0.028300652366260011, angle_deg: 38.14509726496982, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.74148573311439148, intercept_m: 0.027435905828062747, angle_deg: 36.556407377022069, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.78774289884164705, intercept_m: 0.028116252574223007, angle_deg: 38.229021001411638, r_min_m: 0.012750000000000001, r_max_m: 0.02325, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.73909593056420519, intercept_m: 0.027417564488169465, angle_deg: 36.467955879379531, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.69771498850323743, intercept_m: 0.026063852431859991, angle_deg: 34.90405905318412, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.66112613600466286, intercept_m: 0.025692087161655722, angle_deg: 33.46973277569429, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.74871315360277424, intercept_m: 0.026663366473839004, angle_deg: 36.822680736125982, r_min_m: 0.01125, r_max_m: 0.021750000000000002, n_points: 8, n_inliers: 6, iterations: 12, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.70574556307501812, intercept_m: 0.026622363548209665, angle_deg: 35.212361609586132, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.69315230873450862, intercept_m: 0.026305041581196668, angle_deg: 34.727854240366945, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.71867914483680395, intercept_m: 0.026574488639243846, angle_deg: 35.704014469341736, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 5, iterations: 27, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.73063033628342311, intercept_m: 0.026980297366235237, angle_deg: 36.152997387914681, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.72416876618354342, intercept_m: 0.026676447110029724, angle_deg: 35.91088204410552, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.84146186955279112, intercept_m: 0.029370071687438822, angle_deg: 40.079332134851953, r_min_m: 0.012750000000000001, r_max_m: 0.02325, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.65903007686403292, intercept_m: 0.025736999533228676, angle_deg: 33.386083622629528, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.70128655974915399, intercept_m: 0.026802264371414201, angle_deg: 35.041463082829132, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 6, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.6568595556487804, intercept_m: 0.025705651946596634, angle_deg: 33.299292876514187, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.67167400918988374, intercept_m: 0.0260873178001001, angle_deg: 33.888231556107613, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.67290076201975046, intercept_m: 0.025888519197172805, angle_deg: 33.936640094318726, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.64122976811539112, intercept_m: 0.025464348200458637, angle_deg: 32.669201346728343, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 8, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.69535569973119016, intercept_m: 0.026196967354813472, angle_deg: 34.813040464600064, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.6392579138462795, intercept_m: 0.025460702633449753, angle_deg: 32.589069453695785, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.69609802205117999, intercept_m: 0.026521020282691855, angle_deg: 34.84170010644484, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.62616124721840405, intercept_m: 0.025089676946664571, angle_deg: 32.053203319385808, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 9, iterations: 11, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.65163432245333897, intercept_m: 0.026144505194065051, angle_deg: 33.089646016752617, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 8, iterations: 17, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.58022224281274826, intercept_m: 0.024582013954739561, angle_deg: 30.123260498331462, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 10, iterations: 15, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.64249068605031368, intercept_m: 0.025877721784812128, angle_deg: 32.720367116962457, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.56830664752281868, intercept_m: 0.02439487722086359, angle_deg: 29.609857191121495, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 10, iterations: 17, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.62848273300722024, intercept_m: 0.025611683046252366, angle_deg: 32.148652336364158, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.54778260631604025, intercept_m: 0.024159939042898947, angle_deg: 28.713161308506898, r_min_m: 0.00975, r_max_m: 0.026249999999999999, n_points: 12, n_inliers: 11, iterations: 17, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.63887012418691846, intercept_m: 0.025405086984389282, angle_deg: 32.573293632652287, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 10, iterations: 14, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.5601140337271926, intercept_m: 0.024411011609617037, angle_deg: 29.253799946218635, r_min_m: 0.00975, r_max_m: 0.026249999999999999, n_points: 12, n_inliers: 11, iterations: 18, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.64882474395104828, intercept_m: 0.025162972312337998, angle_deg: 32.976504900453861, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.59150774178157417, intercept_m: 0.024740414352766475, angle_deg: 30.604643302445915, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 10, iterations: 13, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.6436906149843824, intercept_m: 0.025494403902647032, angle_deg: 32.769003604276207, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.63715933637529454, intercept_m: 0.025297138064741174, angle_deg: 32.503630129222167, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 16, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.67978143922675949, intercept_m: 0.026199130699278792, angle_deg: 34.207138208365812, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 22, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.57754283120668948, intercept_m: 0.024458358001037947, angle_deg: 30.008274053191244, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.75143605010164516, intercept_m: 0.027160674304449434, angle_deg: 36.922520308419088, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.54855085985416474, intercept_m: 0.024258239855898252, angle_deg: 28.74700839277757, r_min_m: 0.00975, r_max_m: 0.026249999999999999, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.74063208972459305, intercept_m: 0.027048906431597453, angle_deg: 36.524835491692258, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.54679957878757202, intercept_m: 0.024380585657201057, angle_deg: 28.669819919793724, r_min_m: 0.00975, r_max_m: 0.026249999999999999, n_points: 12, n_inliers: 11, iterations: 13, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.64822606318122111, intercept_m: 0.025691781621866756, angle_deg: 32.952358596844569, r_min_m: 0.00975, r_max_m: 0.02325, n_points: 10, n_inliers: 8, iterations: 14, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.64384490706460151, intercept_m: 0.026213645310702881, angle_deg: 32.775253642593675, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.75175215124813088, intercept_m: 0.026997037164901847, angle_deg: 36.934093785727036, r_min_m: 0.01125, r_max_m: 0.021750000000000002, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.64531168298705488, intercept_m: 0.02619888992012594, angle_deg: 32.834625729614409, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.66015722101820218, intercept_m: 0.025834476678165203, angle_deg: 33.431085527612751, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 8, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.64874986351757313, intercept_m: 0.026146724115668644, angle_deg: 32.973485506108133, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.65214739398212929, intercept_m: 0.025825057583705423, angle_deg: 33.110275928041048, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.67276829831905438, intercept_m: 0.026765981056143012, angle_deg: 33.931415630871172, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 9, iterations: 14, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.63983971367207915, intercept_m: 0.025412356457161507, angle_deg: 32.61272746502371, r_min_m: 0.00975, r_max_m: 0.024750000000000001, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.70041397763098123, intercept_m: 0.027166084258897657, angle_deg: 35.007936009501726, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.68341049803709453, intercept_m: 0.026355283157305356, angle_deg: 34.349111183542632, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.78856035779732847, intercept_m: 0.02860176821197067, angle_deg: 38.257911601210701, r_min_m: 0.012750000000000001, r_max_m: 0.02325, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.70465573013311922, intercept_m: 0.026673982376236104, angle_deg: 35.170658211685215, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 31, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.73000086409794263, intercept_m: 0.027411686651935142, angle_deg: 36.129476440941183, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.71725510344982202, intercept_m: 0.026850262558892838, angle_deg: 35.650175594954327, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.68122950494443635, intercept_m: 0.026543557542893909, angle_deg: 34.263845715958446, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.81725321971945897, intercept_m: 0.028052023403156458, angle_deg: 39.257522169240481, r_min_m: 0.01125, r_max_m: 0.021750000000000002, n_points: 8, n_inliers: 7, iterations: 29, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.70910226261267084, intercept_m: 0.027082448916317767, angle_deg: 35.340539780954735, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.73524208227173948, intercept_m: 0.026796006807991921, angle_deg: 36.324890751369558, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.69081381151546128, intercept_m: 0.026797713816041943, angle_deg: 34.637252158388819, r_min_m: 0.01125, r_max_m: 0.024750000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.80646109505689068, intercept_m: 0.027948124698783928, angle_deg: 38.884825624609, r_min_m: 0.01125, r_max_m: 0.021750000000000002, n_points: 8, n_inliers: 6, iterations: 10, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.71582101588020253, intercept_m: 0.027170387347745472, angle_deg: 35.595883462024922, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.78628055274830222, intercept_m: 0.027699761199614009, angle_deg: 38.17728152184246, r_min_m: 0.01125, r_max_m: 0.021750000000000002, n_points: 8, n_inliers: 6, iterations: 14, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.73301590631752289, intercept_m: 0.027418547486550222, angle_deg: 36.242008992221052, r_min_m: 0.01125, r_max_m: 0.02325, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
  profile:
    - [0.00075000000000000002, 0.025488875569941422]
    - [0.0022500000000000003, 0.024680101106796123]
    - [0.0037499999999999999, 0.022540775750400532]
    - [0.0052500000000000003, 0.020736046116253799]
    - [0.0067499999999999999, 0.020215490565875335]
    - [0.0082500000000000004, 0.01956695407517349]
    - [0.00975, 0.018998517320461192]
    - [0.01125, 0.018553699683288308]
    - [0.012750000000000001, 0.017517182379652444]
    - [0.014250000000000001, 0.016710557161808328]
    - [0.01575, 0.01566836986372137]
    - [0.017250000000000001, 0.014575249763778421]
    - [0.018749999999999999, 0.013488787516517619]
    - [0.020250000000000001, 0.012688235911716875]
    - [0.021750000000000002, 0.011414857451704001]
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
