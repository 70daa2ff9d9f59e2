ok: true
error: ""
angle_deg: 38.693571789854147
angle_std_deg: 2.5732202622657847
particles: 11532
simulated_time: 4.0000041185352817
wall_time: 3011.3293138859999
steps: 584924
warnings:
  - funnel cylinder extended from 0.02 m to 0.04176 m to hold 19514 particles
  - max_time 4 s reached in phase 'discharge' before the kinetic-energy criterion (KE per particle 3.96513e-09 J, threshold 1e-09 J); the pile is measured as it is
  - "measurement: pile height 0.02438 m = 16.3 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 5.42 d50 + bottom 5.42 d50"
  - "measurement: 3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 38.693571789854147
  angle_of_repose_std_deg: 2.5732202622657847
  crop_bottom_m: 0.008127537045565807
  crop_reduced: 1
  crop_top_m: 0.008127537045565807
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 3.9651314353949335e-09
  particles_in_flight: 355
  particles_in_funnel: 7614
  particles_in_pile: 11532
  particles_lost: 13
  pile_height_m: 0.024382611136697416
  pile_mass_kg: 0.059098305822466661
  pile_radius_m: 0.031150581454081356
  profile_angle_deg: 38.284377737395261
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 69
  simulated_time_s: 4.0000041185352817
  steps: 584924
  terminated_on_ke: 0
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 3011.3293138859999
measurement:
  mean_deg: 38.693571789854147
  std_deg: 2.5732202622657847
  profile_angle_deg: 38.284377737395261
  d50_m: 0.0015
  apex_z_m: 0.024382611136697416
  pile_height_m: 0.024382611136697416
  crop_top_m: 0.008127537045565807
  crop_bottom_m: 0.008127537045565807
  fit_z_min_m: 0.008127537045565807
  fit_z_max_m: 0.016255074091131611
  crop_reduced: true
  n_particles: 11532
  n_particles_above_plate: 11532
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 69
  n_sides_skipped: 3
  representative_section: 0
  representative_azimuth_rad: 0
  side_angles_deg: [36.695829868721226, 40.569916124804458, 35.457090539238237, 37.16625847997966, 37.371006384867748, 37.476859904376845, 34.978410448415701, 37.135625176303094, 36.480163970940779, 36.53881208866374, 36.716848344538498, 41.684365402308217, 38.003667609989357, 41.857476397146371, 38.898268175119178, 42.280390242913619, 37.748496910257373, 42.355202954968618, 36.862414356160137, 39.865359477257627, 34.9923941566934, 42.86311902388902, 34.879012359706259, 42.265311754021496, 37.786086610083956, 40.309703275233254, 39.960274354332824, 46.318717350953904, 37.810676484252866, 41.365163240805821, 35.659004013430298, 39.597689525761844, 35.468768348488084, 38.551797789390349, 36.208653241603415, 41.035637521890415, 34.02016591681825, 40.325276003695727, 36.616219949504867, 40.052478843528242, 36.72699696224624, 39.131969348381062, 36.095300515394968, 41.823137151493242, 31.952779788050847, 40.192519393648155, 36.284865343977124, 38.17671457238955, 36.79933625317512, 38.770621789892182, 39.262021210639631, 37.337073891865145, 41.988614011939767, 42.228631639890558, 39.567478309719576, 40.382945861103813, 40.383831119259042, 39.39745628116944, 36.478033443499577, 37.651651054607321, 38.351322933577777, 38.484822417801254, 37.001613411725259, 41.132934255105084, 41.014085173170336, 41.572152679991, 39.817164251184423, 42.109268416920266, 37.512499397063721]
  warnings:
    - pile height 0.02438 m = 16.3 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 5.42 d50 + bottom 5.42 d50
    - "3 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.74526381478684578, intercept_m: 0.028009128278304072, angle_deg: 36.695829868721226, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.8561932829656409, intercept_m: 0.031480224422983497, angle_deg: 40.569916124804458, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.71216372323364086, intercept_m: 0.027346352208228418, angle_deg: 35.457090539238237, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.7581135356519394, intercept_m: 0.029153903245968355, angle_deg: 37.16625847997966, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.76375620550135892, intercept_m: 0.028491522632359361, angle_deg: 37.371006384867748, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 14, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.76668552046994043, intercept_m: 0.029258287746881082, angle_deg: 37.476859904376845, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 11, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.69964613175654855, intercept_m: 0.027130270079320836, angle_deg: 34.978410448415701, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.75727194085421223, intercept_m: 0.028807523153044277, angle_deg: 37.135625176303094, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.73942544682926259, intercept_m: 0.028182740046641334, angle_deg: 36.480163970940779, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.74100990417495427, intercept_m: 0.028660688785259542, angle_deg: 36.53881208866374, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.74583456294610717, intercept_m: 0.028228957467735832, angle_deg: 36.716848344538498, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.89047812909119828, intercept_m: 0.032400204079012687, angle_deg: 41.684365402308217, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.78138871684082101, intercept_m: 0.029173123782667482, angle_deg: 38.003667609989357, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 13, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.89590990520688651, intercept_m: 0.03245403906933883, angle_deg: 41.857476397146371, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.8068483750418679, intercept_m: 0.029955483318821873, angle_deg: 38.898268175119178, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.90930455049238978, intercept_m: 0.0328985701654489, angle_deg: 42.280390242913619, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 5, iterations: 13, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.77424076726657776, intercept_m: 0.029161363873385079, angle_deg: 37.748496910257373, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.91169273692881247, intercept_m: 0.032453098890789206, angle_deg: 42.355202954968618, r_min_m: 0.018749999999999999, r_max_m: 0.02775, n_points: 7, n_inliers: 7, iterations: 21, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.74979594491872792, intercept_m: 0.028572660688795267, angle_deg: 36.862414356160137, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.8351030327308927, intercept_m: 0.030459345590911961, angle_deg: 39.865359477257627, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.7000097249774978, intercept_m: 0.027878890955074027, angle_deg: 34.9923941566934, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.92805852455215976, intercept_m: 0.032879431885219294, angle_deg: 42.86311902388902, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.69706523336936244, intercept_m: 0.027550354756087116, angle_deg: 34.879012359706259, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.90882389871658931, intercept_m: 0.032618624381764445, angle_deg: 42.265311754021496, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 16, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.77529064150031513, intercept_m: 0.029244790008454962, angle_deg: 37.786086610083956, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 40, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.84835286970110979, intercept_m: 0.03100118933642268, angle_deg: 40.309703275233254, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.83791879982263084, intercept_m: 0.030751690739197361, angle_deg: 39.960274354332824, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.0471248648585829, intercept_m: 0.035251816935605834, angle_deg: 46.318717350953904, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.77597801069194283, intercept_m: 0.029074742982613016, angle_deg: 37.810676484252866, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 4, iterations: 8, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.88053857364513033, intercept_m: 0.031660681204177636, angle_deg: 41.365163240805821, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.71748848397997789, intercept_m: 0.027720120509644008, angle_deg: 35.659004013430298, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.827204025015572, intercept_m: 0.030706360882520684, angle_deg: 39.597689525761844, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.71247095498738688, intercept_m: 0.027561929540588396, angle_deg: 35.468768348488084, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.79691302513628626, intercept_m: 0.029895600661236484, angle_deg: 38.551797789390349, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.73212131443795936, intercept_m: 0.028051600396540508, angle_deg: 36.208653241603415, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 8, iterations: 25, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.87037933500014608, intercept_m: 0.031267173430979074, angle_deg: 41.035637521890415, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.67502072919077494, intercept_m: 0.026663088186264464, angle_deg: 34.02016591681825, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.84882038473976518, intercept_m: 0.030803132257274254, angle_deg: 40.325276003695727, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 22, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.74310486515940055, intercept_m: 0.028214065496652636, angle_deg: 36.616219949504867, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.84066165523942549, intercept_m: 0.030624755658272686, angle_deg: 40.052478843528242, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 24, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.74611025634252082, intercept_m: 0.028384516329377402, angle_deg: 36.72699696224624, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.81360485525063475, intercept_m: 0.030231846175795943, angle_deg: 39.131969348381062, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 25, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.72908691329074082, intercept_m: 0.027849504949230511, angle_deg: 36.095300515394968, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.89483009469716634, intercept_m: 0.031820088833218421, angle_deg: 41.823137151493242, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.62372399501752784, intercept_m: 0.025461826264146194, angle_deg: 31.952779788050847, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.84484174454347405, intercept_m: 0.030727101452890364, angle_deg: 40.192519393648155, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 48, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.73416642304197277, intercept_m: 0.028028145397920676, angle_deg: 36.284865343977124, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.78626454019881642, intercept_m: 0.029603175772174806, angle_deg: 38.17671457238955, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.74807751124855015, intercept_m: 0.028113847894731439, angle_deg: 36.79933625317512, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.80317677936026488, intercept_m: 0.029919234668816734, angle_deg: 38.770621789892182, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.81738419700127396, intercept_m: 0.029602688227340256, angle_deg: 39.262021210639631, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.76281893174059789, intercept_m: 0.028420104257102553, angle_deg: 37.337073891865145, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.9000442755130037, intercept_m: 0.031394607542220232, angle_deg: 41.988614011939767, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.90765561865058131, intercept_m: 0.03172967210516657, angle_deg: 42.228631639890558, r_min_m: 0.017250000000000001, r_max_m: 0.024750000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.82631632334173233, intercept_m: 0.030235870655761127, angle_deg: 39.567478309719576, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 19, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.85055359509112038, intercept_m: 0.030702483494065392, angle_deg: 40.382945861103813, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.85058022376488751, intercept_m: 0.030594689944520848, angle_deg: 40.383831119259042, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 18, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.82133491223676114, intercept_m: 0.030066107073594237, angle_deg: 39.39745628116944, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.73936793294734149, intercept_m: 0.028510930423284245, angle_deg: 36.478033443499577, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.77154078338110654, intercept_m: 0.029290689232284468, angle_deg: 37.651651054607321, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 4, iterations: 12, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.79120788638915474, intercept_m: 0.029753745631871342, angle_deg: 38.351322933577777, r_min_m: 0.017250000000000001, r_max_m: 0.02775, n_points: 8, n_inliers: 6, iterations: 34, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.79500350268353159, intercept_m: 0.029760094054620739, angle_deg: 38.484822417801254, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 50, converged: false}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.75359820049431014, intercept_m: 0.028871509088033865, angle_deg: 37.001613411725259, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 6, iterations: 22, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.8733683536664627, intercept_m: 0.03161182160268354, angle_deg: 41.132934255105084, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 5, iterations: 15, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.8697184284832864, intercept_m: 0.030527546804073758, angle_deg: 41.014085173170336, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.88697277600308722, intercept_m: 0.032084561271999941, angle_deg: 41.572152679991, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.83367624300308418, intercept_m: 0.02964825594906987, angle_deg: 39.817164251184423, r_min_m: 0.017250000000000001, r_max_m: 0.024750000000000001, n_points: 6, n_inliers: 4, iterations: 19, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.90386321522056912, intercept_m: 0.032525719011691191, angle_deg: 42.109268416920266, r_min_m: 0.018749999999999999, r_max_m: 0.026249999999999999, n_points: 6, n_inliers: 6, iterations: 32, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.76767364965719775, intercept_m: 0.028378967097830811, angle_deg: 37.512499397063721, r_min_m: 0.017250000000000001, r_max_m: 0.026249999999999999, n_points: 7, n_inliers: 5, iterations: 31, converged: true}
  profile:
    - [0.00075000000000000002, 0.021307584807490988]
    - [0.0022500000000000003, 0.022558346619899403]
    - [0.0037499999999999999, 0.022556739399789954]
    - [0.0052500000000000003, 0.02234373023300408]
    - [0.0067499999999999999, 0.021980453929325225]
    - [0.0082500000000000004, 0.021343939553559121]
    - [0.00975, 0.02074910747063427]
    - [0.01125, 0.019901079253678851]
    - [0.012750000000000001, 0.019044235926900833]
    - [0.014250000000000001, 0.017691344133172037]
    - [0.01575, 0.016828540354627945]
    - [0.017250000000000001, 0.01588400797477001]
    - [0.018749999999999999, 0.014546883472893183]
    - [0.020250000000000001, 0.013439354687159105]
    - [0.021750000000000002, 0.01244250654025808]
    - [0.02325, 0.011197867966253125]
    - [0.024750000000000001, 0.0098796929623576404]
    - [0.026249999999999999, 0.0087014291716081167]
    - [0.02775, 0.0073099289841499137]
    - [0.029250000000000002, 0.005724581785860574]
    - [0.03075, 0.0043682346189018832]
    - [0.032250000000000001, 0.0027511270544748633]
    - [0.033750000000000002, 0.0017839696424305725]
    - [0.035250000000000004, 0.0014999115962131221]
