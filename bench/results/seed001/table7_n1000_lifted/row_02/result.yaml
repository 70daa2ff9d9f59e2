ok: true
error: ""
angle_deg: 38.409197193047689
angle_std_deg: 5.4277230009901425
particles: 1000
simulated_time: 0.43331485964873517
wall_time: 132.56327983200001
steps: 63364
warnings:
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 38.409197193047689
  angle_of_repose_std_deg: 5.4277230009901425
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.38139695019775932
  funnel_outlet_height_m: 0.015706119211304964
  kinetic_energy_per_particle_j: 8.8894221805493525e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.0099435320446720661
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012726503158372603
  profile_angle_deg: 36.551616401663047
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.43331485964873517
  steps: 63364
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 132.56327983200001
measurement:
  mean_deg: 38.409197193047689
  std_deg: 5.4277230009901425
  profile_angle_deg: 36.551616401663047
  d50_m: 0.0015
  apex_z_m: 0.0099435320446720661
  pile_height_m: 0.0099435320446720661
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.006943532044672066
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 2
  representative_azimuth_rad: 0.17453292519943295
  side_angles_deg: [45.799327832561069, 43.4340685557559, 45.729334929224926, 38.940857674304816, 47.51856458506311, 29.544661816476943, 40.848816579221264, 41.702363461068472, 42.770805379002525, 33.750814530736406, 39.398779404911487, 33.750814530736406, 44.788016078905649, 34.242573321578831, 39.189975081871566, 38.380970781275579, 28.215447580235857, 37.255750566687389, 44.873581209941676, 48.605831588204417, 44.006141160915725, 41.51651515623945, 36.759781797307433, 34.358165720923417, 47.039412276183683, 43.772354075742001, 47.277477027825498, 41.551019520271801, 41.390453919082596, 36.951525239252099, 36.393217175129628, 38.269944733957566, 41.436128719572388, 38.442766779508453, 36.754590886449648, 39.579546374355537, 37.768139645706682, 37.236851376349094, 42.220669902986387, 39.535589983803135, 39.683977634239241, 38.042161467748201, 35.197994362963044, 36.37391054479621, 34.804257982014839, 36.785294752356791, 27.777925673585163, 30.586441962308133, 34.844699976014994, 31.494642115838214, 28.570280006668703, 36.64685522414085, 33.552277033065394, 36.727396481978154, 36.506914741551796, 28.564432956994839, 38.166748544561834, 31.330501118263157, 29.852639641179692, 32.361355173810594, 37.341050112774255, 31.919971617839217, 35.872825700201886, 34.212493909983408, 39.795762235708821, 50.053286205599271, 40.882546295195105, 50.866198816432707, 35.115499673370095, 43.564836179184695, 43.857101436736166, 43.10827136300103]
  warnings:
    - 1 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.0282984295021067, intercept_m: 0.015658540092070766, angle_deg: 45.799327832561069, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 5, iterations: 16, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.94677996763510153, intercept_m: 0.014326279527307027, angle_deg: 43.4340685557559, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.0257882508861411, intercept_m: 0.015426986181414861, angle_deg: 45.729334929224926, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.80807634780036741, intercept_m: 0.012843084486465513, angle_deg: 38.940857674304816, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.0920186501519977, intercept_m: 0.015795568223707764, angle_deg: 47.51856458506311, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.56680224383790467, intercept_m: 0.010539969360504619, angle_deg: 29.544661816476943, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 22, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.86466476064286335, intercept_m: 0.013621587432037003, angle_deg: 40.848816579221264, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 4, iterations: 25, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.8910414982120427, intercept_m: 0.013865887820545424, angle_deg: 41.702363461068472, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.92506412742650246, intercept_m: 0.014345927938713506, angle_deg: 42.770805379002525, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.66819920138005695, intercept_m: 0.011657041494234925, angle_deg: 33.750814530736406, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.82137358407621686, intercept_m: 0.01315148576599021, angle_deg: 39.398779404911487, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 4, iterations: 50, converged: false}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.66819920138005695, intercept_m: 0.011657041494234925, angle_deg: 33.750814530736406, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.99262760809557227, intercept_m: 0.014509656885903296, angle_deg: 44.788016078905649, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.68068607088312683, intercept_m: 0.011782627161766354, angle_deg: 34.242573321578831, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.81528878903469038, intercept_m: 0.013433115877190999, angle_deg: 39.189975081871566, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.79204961407106633, intercept_m: 0.012594695808290923, angle_deg: 38.380970781275579, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.53654247144953882, intercept_m: 0.010813410844074058, angle_deg: 28.215447580235857, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 4, iterations: 10, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.76057608368705831, intercept_m: 0.012102519935993357, angle_deg: 37.255750566687389, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.99559685980365309, intercept_m: 0.015294187442286876, angle_deg: 44.873581209941676, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.1345101057077316, intercept_m: 0.016027592449713808, angle_deg: 48.605831588204417, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 14, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.96589593419577791, intercept_m: 0.015415992427417875, angle_deg: 44.006141160915725, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.8852392591458923, intercept_m: 0.013612637768974057, angle_deg: 41.51651515623945, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.74700137463528493, intercept_m: 0.012799186450812841, angle_deg: 36.759781797307433, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.68364236316286719, intercept_m: 0.011266447375867917, angle_deg: 34.358165720923417, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.0738487136200299, intercept_m: 0.016750296240530291, angle_deg: 47.039412276183683, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.95803971229000984, intercept_m: 0.014470894694625978, angle_deg: 43.772354075742001, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.0828352341541307, intercept_m: 0.016864283594280972, angle_deg: 47.277477027825498, r_min_m: 0.0093749999999999997, r_max_m: 0.013875, n_points: 7, n_inliers: 6, iterations: 26, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.88631397168816806, intercept_m: 0.013627258917042308, angle_deg: 41.551019520271801, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.88132252703796354, intercept_m: 0.014456397486128279, angle_deg: 41.390453919082596, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 5, iterations: 17, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.75222842988077887, intercept_m: 0.012652608777827758, angle_deg: 36.951525239252099, r_min_m: 0.0086250000000000007, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.7370808705699573, intercept_m: 0.012484510099318965, angle_deg: 36.393217175129628, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 25, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.78890102682850882, intercept_m: 0.013169688551785776, angle_deg: 38.269944733957566, r_min_m: 0.0086250000000000007, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.88273988855056951, intercept_m: 0.013968609504945396, angle_deg: 41.436128719572388, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.79380627538940107, intercept_m: 0.013311991668186996, angle_deg: 38.442766779508453, r_min_m: 0.0086250000000000007, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.74686023074503582, intercept_m: 0.012806051892808161, angle_deg: 36.754590886449648, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.82667082865934982, intercept_m: 0.013733850525391529, angle_deg: 39.579546374355537, r_min_m: 0.0086250000000000007, r_max_m: 0.014625000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.77478925254673314, intercept_m: 0.013040790698461133, angle_deg: 37.768139645706682, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.76005554906824613, intercept_m: 0.012963329197919439, angle_deg: 37.236851376349094, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.90740221267486298, intercept_m: 0.014539404076035087, angle_deg: 42.220669902986387, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.82538018160275728, intercept_m: 0.013539148463590403, angle_deg: 39.535589983803135, r_min_m: 0.0086250000000000007, r_max_m: 0.013875, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.82974371571064554, intercept_m: 0.013855390427353079, angle_deg: 39.683977634239241, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.78247133691704285, intercept_m: 0.012946613784126005, angle_deg: 38.042161467748201, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.70536997815081681, intercept_m: 0.012379831656829576, angle_deg: 35.197994362963044, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.73656096669872284, intercept_m: 0.01242277241687657, angle_deg: 36.37391054479621, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.69512832528487378, intercept_m: 0.012239513385269225, angle_deg: 34.804257982014839, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.74769536457928087, intercept_m: 0.012580366221043802, angle_deg: 36.785294752356791, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.52674792092837508, intercept_m: 0.010690749425448998, angle_deg: 27.777925673585163, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.59107900103006705, intercept_m: 0.011010836425328244, angle_deg: 30.586441962308133, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 16, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.69617575248957964, intercept_m: 0.012314412380852454, angle_deg: 34.844699976014994, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.61267216644474953, intercept_m: 0.011322679218866361, angle_deg: 31.494642115838214, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 18, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.54454498434937737, intercept_m: 0.010847555666587712, angle_deg: 28.570280006668703, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 11, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.74393513796249033, intercept_m: 0.01253530200214375, angle_deg: 36.64685522414085, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 22, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.66319847916804409, intercept_m: 0.011790903436355147, angle_deg: 33.552277033065394, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.74612111103064627, intercept_m: 0.01255215132574407, angle_deg: 36.727396481978154, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 20, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.74014785687390938, intercept_m: 0.012337822569051464, angle_deg: 36.506914741551796, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.54441268054432157, intercept_m: 0.010557424025624689, angle_deg: 28.564432956994839, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.78598310690470274, intercept_m: 0.012733759110724698, angle_deg: 38.166748544561834, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.60873890620911186, intercept_m: 0.011220136327634357, angle_deg: 31.330501118263157, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.57392611490423451, intercept_m: 0.010320158534838567, angle_deg: 29.852639641179692, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 25, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.63367358177600919, intercept_m: 0.011113667310574147, angle_deg: 32.361355173810594, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.76292871797581185, intercept_m: 0.012332920053941055, angle_deg: 37.341050112774255, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.62292890467890427, intercept_m: 0.011091693083073185, angle_deg: 31.919971617839217, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.72315671983587893, intercept_m: 0.011973855077795878, angle_deg: 35.872825700201886, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 12, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.67991811742632369, intercept_m: 0.011486011629927958, angle_deg: 34.212493909983408, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.83304329116995646, intercept_m: 0.012790539626662196, angle_deg: 39.795762235708821, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.1940069958356527, intercept_m: 0.017681649403116746, angle_deg: 50.053286205599271, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.86569411398744689, intercept_m: 0.013213870552073865, angle_deg: 40.882546295195105, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 26, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.2290176093833025, intercept_m: 0.017970907874755915, angle_deg: 50.866198816432707, r_min_m: 0.0093749999999999997, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.70321599043550598, intercept_m: 0.011716383614958871, angle_deg: 35.115499673370095, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.9511175327176068, intercept_m: 0.015036927896021736, angle_deg: 43.564836179184695, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.96088045641390107, intercept_m: 0.01435414598672765, angle_deg: 43.857101436736166, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.93605426519898305, intercept_m: 0.014788791999586777, angle_deg: 43.10827136300103, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
  profile:
    - [0.00037500000000000001, 0.0088362294690289191]
    - [0.0011250000000000001, 0.0088492903952312602]
    - [0.0018749999999999999, 0.0088684227576152422]
    - [0.0026250000000000002, 0.0090634815496069311]
    - [0.003375, 0.0087189878125423833]
    - [0.0041250000000000002, 0.0085289964978655271]
    - [0.004875, 0.0080449497174122867]
    - [0.0056249999999999998, 0.0079429008293022789]
    - [0.0063750000000000005, 0.007435626100795188]
    - [0.0071250000000000003, 0.0071956032070446697]
    - [0.0078750000000000001, 0.0067368570949261526]
    - [0.0086250000000000007, 0.0060061233938764969]
    - [0.0093749999999999997, 0.0054664513712060952]
    - [0.010125, 0.0049223576098531112]
    - [0.010875000000000001, 0.0045701288536898225]
    - [0.011625, 0.0038654027009908695]
    - [0.012375000000000001, 0.0032814532434818928]
    - [0.013125, 0.0019508502456031757]
