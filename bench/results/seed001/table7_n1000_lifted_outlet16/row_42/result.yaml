ok: true
error: ""
angle_deg: 36.126197801288384
angle_std_deg: 5.343989703015545
particles: 1000
simulated_time: 0.52117593718132771
wall_time: 40.719939771999996
steps: 76212
warnings:
  []
metrics:
  angle_of_repose_deg: 36.126197801288384
  angle_of_repose_std_deg: 5.343989703015545
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.34745062478750588
  funnel_outlet_height_m: 0.018679950962069855
  kinetic_energy_per_particle_j: 6.1830766260606088e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011869077627768466
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.015542158003310134
  profile_angle_deg: 34.195828799435468
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.52117593718132771
  steps: 76212
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 40.719939771999996
measurement:
  mean_deg: 36.126197801288384
  std_deg: 5.343989703015545
  profile_angle_deg: 34.195828799435468
  d50_m: 0.0015
  apex_z_m: 0.011869077627768466
  pile_height_m: 0.011869077627768466
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0088690776277684652
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 9
  representative_azimuth_rad: 0.78539816339744828
  side_angles_deg: [44.832235132762001, 30.61848377222265, 40.076782073741271, 29.369034314919436, 33.244452031812081, 31.81372486976144, 35.931117160742282, 33.047125393649686, 34.064517109846591, 32.489009727277477, 33.19255015183554, 35.127753507947098, 33.718954117128924, 43.973812473996865, 31.181832351043692, 43.869297019629023, 36.191361550848313, 41.047929897908297, 39.65190765925869, 32.643265983600372, 38.911868296381968, 29.560242378271333, 40.33066825958015, 28.475173925416698, 38.034381929943265, 27.214898176330518, 33.184044100137079, 27.874761497955113, 37.33415504639342, 27.848846424738444, 40.890503362931057, 27.432061803769979, 34.667403772010438, 31.771676152588778, 34.537017104320313, 31.966689940323658, 35.747729270364694, 39.622090806536669, 38.110691309811102, 38.522622125452379, 50.332138885316034, 35.269744461472577, 40.689287543523591, 36.495813049737755, 44.008602161118183, 38.696178890296764, 36.294713819564095, 40.317268172703692, 32.918052405723927, 46.261806525996441, 27.871459789239108, 37.611729606094322, 25.563906450472977, 34.147410540093865, 28.372051797883067, 35.03097246771209, 29.786455901302837, 35.098399316041686, 34.844804523537768, 35.587727902914772, 38.297260517917771, 36.778530431652541, 39.717365557410801, 36.175121450492391, 40.227587683963009, 43.938633361461065, 37.789160672672331, 42.812010958740302, 37.089000991984157, 45.297300991760061, 32.433524818461208, 47.209548062313964]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.99416098164178457, intercept_m: 0.013819299513762264, angle_deg: 44.832235132762001, r_min_m: 0.0026250000000000002, r_max_m: 0.012375000000000001, n_points: 14, n_inliers: 14, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.59183386812583905, intercept_m: 0.010691794651141142, angle_deg: 30.61848377222265, r_min_m: 0.003375, r_max_m: 0.015375, n_points: 17, n_inliers: 17, iterations: 14, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.84138585192283477, intercept_m: 0.012822521814181437, angle_deg: 40.076782073741271, r_min_m: 0.003375, r_max_m: 0.013875, n_points: 15, n_inliers: 15, iterations: 9, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.56275921148227492, intercept_m: 0.010780000444102669, angle_deg: 29.369034314919436, r_min_m: 0.0018749999999999999, r_max_m: 0.016875000000000001, n_points: 21, n_inliers: 21, iterations: 15, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.65549028515841801, intercept_m: 0.01168895503180792, angle_deg: 33.244452031812081, r_min_m: 0.0011250000000000001, r_max_m: 0.016125, n_points: 21, n_inliers: 20, iterations: 13, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.62035795103247815, intercept_m: 0.0109741897777875, angle_deg: 31.81372486976144, r_min_m: 0.003375, r_max_m: 0.014625000000000001, n_points: 16, n_inliers: 16, iterations: 15, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.7247072825874824, intercept_m: 0.012275306767796524, angle_deg: 35.931117160742282, r_min_m: 0.0026250000000000002, r_max_m: 0.015375, n_points: 18, n_inliers: 18, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.65057758194573023, intercept_m: 0.011156121542216896, angle_deg: 33.047125393649686, r_min_m: 0.003375, r_max_m: 0.014625000000000001, n_points: 16, n_inliers: 16, iterations: 9, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.67614810211815624, intercept_m: 0.012215401699314432, angle_deg: 34.064517109846591, r_min_m: 0.0026250000000000002, r_max_m: 0.016125, n_points: 19, n_inliers: 19, iterations: 11, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.6368006269710681, intercept_m: 0.01094868544029998, angle_deg: 32.489009727277477, r_min_m: 0.003375, r_max_m: 0.014625000000000001, n_points: 16, n_inliers: 16, iterations: 11, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.65419597659455753, intercept_m: 0.012070395473711, angle_deg: 33.19255015183554, r_min_m: 0.004875, r_max_m: 0.015375, n_points: 15, n_inliers: 14, iterations: 15, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.70353566959681058, intercept_m: 0.011348954443766471, angle_deg: 35.127753507947098, r_min_m: 0.003375, r_max_m: 0.013875, n_points: 15, n_inliers: 15, iterations: 9, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.6673951515386517, intercept_m: 0.012165499470460295, angle_deg: 33.718954117128924, r_min_m: 0.004875, r_max_m: 0.015375, n_points: 15, n_inliers: 14, iterations: 12, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.96480587373475879, intercept_m: 0.013155042006879435, angle_deg: 43.973812473996865, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 13, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.60518822516517656, intercept_m: 0.011422931516058353, angle_deg: 31.181832351043692, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.96128991862421509, intercept_m: 0.013194722864550432, angle_deg: 43.869297019629023, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.73165785624216562, intercept_m: 0.012651773441163803, angle_deg: 36.191361550848313, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 17, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.87075647667193068, intercept_m: 0.012228384433227275, angle_deg: 41.047929897908297, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.82879907007559228, intercept_m: 0.013376744817027077, angle_deg: 39.65190765925869, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 12, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.64059117423146172, intercept_m: 0.011167972280212893, angle_deg: 32.643265983600372, r_min_m: 0.0011250000000000001, r_max_m: 0.015375, n_points: 20, n_inliers: 20, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.8072403438826572, intercept_m: 0.012992489209428531, angle_deg: 38.911868296381968, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.56716159354468354, intercept_m: 0.01083715112761381, angle_deg: 29.560242378271333, r_min_m: 0.00037500000000000001, r_max_m: 0.015375, n_points: 21, n_inliers: 21, iterations: 11, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.84898231806557023, intercept_m: 0.013207553318869745, angle_deg: 40.33066825958015, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.5423947985537334, intercept_m: 0.010725914521783737, angle_deg: 28.475173925416698, r_min_m: 0.00037500000000000001, r_max_m: 0.016125, n_points: 22, n_inliers: 22, iterations: 9, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.7822524496583676, intercept_m: 0.01261274270451314, angle_deg: 38.034381929943265, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 18, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.51425893585339699, intercept_m: 0.010690429326767273, angle_deg: 27.214898176330518, r_min_m: 0.00037500000000000001, r_max_m: 0.016125, n_points: 22, n_inliers: 22, iterations: 12, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.65398400238828991, intercept_m: 0.011157961988145598, angle_deg: 33.184044100137079, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 9, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.52890889272578945, intercept_m: 0.010916617789050695, angle_deg: 27.874761497955113, r_min_m: 0.00037500000000000001, r_max_m: 0.016875000000000001, n_points: 23, n_inliers: 23, iterations: 12, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.76273834777736094, intercept_m: 0.012177073728318775, angle_deg: 37.33415504639342, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 12, iterations: 19, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.52833019834396355, intercept_m: 0.010773304677985422, angle_deg: 27.848846424738444, r_min_m: 0.00037500000000000001, r_max_m: 0.016875000000000001, n_points: 23, n_inliers: 23, iterations: 15, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.86593709833181032, intercept_m: 0.01266127385232629, angle_deg: 40.890503362931057, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 15, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.51906090915526737, intercept_m: 0.010751029982892733, angle_deg: 27.432061803769979, r_min_m: 0.0026250000000000002, r_max_m: 0.016875000000000001, n_points: 19, n_inliers: 18, iterations: 19, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.69159147579514191, intercept_m: 0.011273524187180592, angle_deg: 34.667403772010438, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.61934209218282499, intercept_m: 0.011248870868826751, angle_deg: 31.771676152588778, r_min_m: 0.0026250000000000002, r_max_m: 0.015375, n_points: 18, n_inliers: 18, iterations: 11, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.68823262628985959, intercept_m: 0.011267076837764413, angle_deg: 34.537017104320313, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 13, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.62406127235571218, intercept_m: 0.011126907776230471, angle_deg: 31.966689940323658, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 11, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.71983681940225397, intercept_m: 0.011730631369995135, angle_deg: 35.747729270364694, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 10, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.82792157779630393, intercept_m: 0.013237294525461513, angle_deg: 39.622090806536669, r_min_m: 0.003375, r_max_m: 0.013875, n_points: 15, n_inliers: 14, iterations: 13, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.78440152399244312, intercept_m: 0.012412601112610194, angle_deg: 38.110691309811102, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 14, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.79608076632524716, intercept_m: 0.012917733876573398, angle_deg: 38.522622125452379, r_min_m: 0.003375, r_max_m: 0.013875, n_points: 15, n_inliers: 15, iterations: 8, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.2058814964374129, intercept_m: 0.015143703384889939, angle_deg: 50.332138885316034, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 31, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.70724697823091387, intercept_m: 0.012045296269698783, angle_deg: 35.269744461472577, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 10, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.85981045431314296, intercept_m: 0.012267108948465855, angle_deg: 40.689287543523591, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 9, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.73984799283039338, intercept_m: 0.012586274252282148, angle_deg: 36.495813049737755, r_min_m: 0.0041250000000000002, r_max_m: 0.015375, n_points: 16, n_inliers: 15, iterations: 15, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.96597896299730479, intercept_m: 0.013480632080860937, angle_deg: 44.008602161118183, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.80104158034420325, intercept_m: 0.012957561344222693, angle_deg: 38.696178890296764, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 10, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.7344309926223479, intercept_m: 0.012484268165807132, angle_deg: 36.294713819564095, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.84857995154403865, intercept_m: 0.013199077991560519, angle_deg: 40.317268172703692, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 14, n_inliers: 14, iterations: 11, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.64737604152141293, intercept_m: 0.011667000809552457, angle_deg: 32.918052405723927, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.0450446429164251, intercept_m: 0.01436062382730037, angle_deg: 46.261806525996441, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.52883514880927551, intercept_m: 0.01105664246667871, angle_deg: 27.871459789239108, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 13, iterations: 15, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.77042985533200403, intercept_m: 0.012661999019495392, angle_deg: 37.611729606094322, r_min_m: 0.003375, r_max_m: 0.013875, n_points: 15, n_inliers: 15, iterations: 11, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.47834539481863647, intercept_m: 0.010386653972608319, angle_deg: 25.563906450472977, r_min_m: 0.0041250000000000002, r_max_m: 0.015375, n_points: 16, n_inliers: 15, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.67825835700575943, intercept_m: 0.012078484893223643, angle_deg: 34.147410540093865, r_min_m: 0.003375, r_max_m: 0.015375, n_points: 17, n_inliers: 17, iterations: 8, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.54006775402563023, intercept_m: 0.011037738973646995, angle_deg: 28.372051797883067, r_min_m: 0.0041250000000000002, r_max_m: 0.015375, n_points: 16, n_inliers: 16, iterations: 13, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.70101345201788046, intercept_m: 0.012732116720063203, angle_deg: 35.03097246771209, r_min_m: 0.003375, r_max_m: 0.016125, n_points: 18, n_inliers: 15, iterations: 18, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.57239151969823854, intercept_m: 0.011177405757362155, angle_deg: 29.786455901302837, r_min_m: 0.0041250000000000002, r_max_m: 0.014625000000000001, n_points: 15, n_inliers: 15, iterations: 12, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.70277003542871519, intercept_m: 0.012535887514064125, angle_deg: 35.098399316041686, r_min_m: 0.0011250000000000001, r_max_m: 0.016125, n_points: 21, n_inliers: 21, iterations: 10, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.69617846155112961, intercept_m: 0.01192252376611668, angle_deg: 34.844804523537768, r_min_m: 0.0041250000000000002, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 8, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.71560576077911464, intercept_m: 0.012580673899587388, angle_deg: 35.587727902914772, r_min_m: 0.003375, r_max_m: 0.016125, n_points: 17, n_inliers: 16, iterations: 10, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.789674780932484, intercept_m: 0.012183653988822894, angle_deg: 38.297260517917771, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 12, iterations: 15, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.74751132009303478, intercept_m: 0.012731926829560238, angle_deg: 36.778530431652541, r_min_m: 0.0026250000000000002, r_max_m: 0.014625000000000001, n_points: 16, n_inliers: 16, iterations: 10, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.8307281152501228, intercept_m: 0.012250148161375913, angle_deg: 39.717365557410801, r_min_m: 0.0026250000000000002, r_max_m: 0.013125, n_points: 14, n_inliers: 12, iterations: 14, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.73122276950031639, intercept_m: 0.012518381155312187, angle_deg: 36.175121450492391, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 13, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.84589120488164804, intercept_m: 0.012247224431988831, angle_deg: 40.227587683963009, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 11, iterations: 15, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.96362105004292631, intercept_m: 0.013331772600777591, angle_deg: 43.938633361461065, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 21, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.77537654680297285, intercept_m: 0.011569297747548857, angle_deg: 37.789160672672331, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.92639961692142403, intercept_m: 0.012746429141473049, angle_deg: 42.812010958740302, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 15, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.75599233241820019, intercept_m: 0.011189959263139961, angle_deg: 37.089000991984157, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 14, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.01043198631419, intercept_m: 0.013516827689213369, angle_deg: 45.297300991760061, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 8, iterations: 19, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.63544037256583541, intercept_m: 0.010904843017646024, angle_deg: 32.433524818461208, r_min_m: 0.003375, r_max_m: 0.014625000000000001, n_points: 16, n_inliers: 16, iterations: 11, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.0802628158202343, intercept_m: 0.014125652169280205, angle_deg: 47.209548062313964, r_min_m: 0.0041250000000000002, r_max_m: 0.011625, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
  profile:
    - [0.00037500000000000001, 0.010595837491529923]
    - [0.0011250000000000001, 0.010780296747169536]
    - [0.0018749999999999999, 0.010811755547396273]
    - [0.0026250000000000002, 0.010828727760888494]
    - [0.003375, 0.01034179380366726]
    - [0.0041250000000000002, 0.0097089652933533936]
    - [0.004875, 0.0091563132211585924]
    - [0.0056249999999999998, 0.0079087257489861458]
    - [0.0063750000000000005, 0.0072214246091877772]
    - [0.0071250000000000003, 0.0060461517359872386]
    - [0.0078750000000000001, 0.0053470268414229942]
    - [0.0086250000000000007, 0.0044988642340818953]
    - [0.0093749999999999997, 0.004219456882711671]
    - [0.010125, 0.0040416116963638681]
    - [0.010875000000000001, 0.0034571524066907273]
    - [0.011625, 0.0039270138353250609]
    - [0.012375000000000001, 0.0036326823112211399]
    - [0.013125, 0.0035061850747587927]
    - [0.013875, 0.0030551823690784488]
    - [0.014625000000000001, 0.0027505713375975418]
    - [0.015375, 0.0018176863841856386]
    - [0.016125, 0.0017825472848468987]
