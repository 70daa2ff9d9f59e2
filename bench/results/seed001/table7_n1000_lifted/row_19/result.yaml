ok: true
error: ""
angle_deg: 50.659375978447564
angle_std_deg: 7.4450938743864263
particles: 1000
simulated_time: 0.54513804923581877
wall_time: 119.054488898
steps: 79716
warnings:
  []
metrics:
  angle_of_repose_deg: 50.659375978447564
  angle_of_repose_std_deg: 7.4450938743864263
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.46127065704541448
  funnel_outlet_height_m: 0.018295890515219321
  kinetic_energy_per_particle_j: 7.3799011404100397e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.012453386084514177
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012112503270557705
  profile_angle_deg: 51.39242032792415
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.54513804923581877
  steps: 79716
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 119.054488898
measurement:
  mean_deg: 50.659375978447564
  std_deg: 7.4450938743864263
  profile_angle_deg: 51.39242032792415
  d50_m: 0.0015
  apex_z_m: 0.012453386084514177
  pile_height_m: 0.012453386084514177
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.009453386084514178
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 13
  representative_azimuth_rad: 1.1344640137963142
  side_angles_deg: [51.314006661584635, 60.579795301808637, 57.395289335098269, 60.073469144296375, 62.713663543017866, 50.563617912701119, 55.353923866407335, 55.615947120019868, 54.770443722604455, 57.683063706403189, 56.671772828327235, 45.206451069496815, 54.955200751511484, 47.554821858981498, 47.88605782789417, 45.343781471836145, 44.501105219185341, 46.10840881279583, 47.571616659250196, 52.166733836593949, 44.913611825747651, 52.628854006147421, 45.590559507456526, 42.998566696519958, 52.230281256090457, 43.111587362803789, 52.232672382934524, 49.209184248548929, 57.858506778748698, 46.043205944741928, 53.315250228217067, 50.13429634462117, 53.254367928466891, 46.470267033517779, 55.46318019525463, 47.273792746011324, 55.10901605918334, 45.693900097699675, 58.07980167917929, 45.709254664657081, 58.40959479549376, 46.345040698754318, 58.692290320849061, 49.58128760636604, 58.689340156061739, 51.791934492704129, 54.949026015487561, 46.500686644815787, 58.728174663684506, 55.99111102550863, 53.316195579395043, 56.803296542247303, 54.68865749478126, 53.121551188919327, 50.298119690687898, 45.744421240350263, 50.959654204112766, 48.244062685869572, 54.413055894276333, 35.627654842378597, 52.769662193605555, 35.1861556841585, 59.847368760758116, 28.490666179334298, 59.836623330811783, 25.569793232935226, 41.452892866056217, 34.483878225525004, 60.579795301808637, 44.181922605839844, 60.579795301808637, 50.252033346476217]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.2488295652157038, intercept_m: 0.017717041492201695, angle_deg: 51.314006661584635, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.7732516984267677, intercept_m: 0.023233280437807553, angle_deg: 60.579795301808637, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.5633732186456135, intercept_m: 0.020515967504540489, angle_deg: 57.395289335098269, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 28, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.7371913412311963, intercept_m: 0.022933089356344971, angle_deg: 60.073469144296375, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.9385986797252748, intercept_m: 0.023677824273424474, angle_deg: 62.713663543017866, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 33, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.2158450328929276, intercept_m: 0.016926477614849906, angle_deg: 50.563617912701119, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.4470914305157783, intercept_m: 0.019514720841918409, angle_deg: 55.353923866407335, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 24, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.4613355141498927, intercept_m: 0.019485340832880418, angle_deg: 55.615947120019868, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.4160390049200566, intercept_m: 0.019280544242847728, angle_deg: 54.770443722604455, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.580808825368349, intercept_m: 0.020607759809094905, angle_deg: 57.683063706403189, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.5207213106243154, intercept_m: 0.02065372408354919, angle_deg: 56.671772828327235, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 20, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.0072325939660225, intercept_m: 0.014766267204751066, angle_deg: 45.206451069496815, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.425774005767509, intercept_m: 0.01977832943470418, angle_deg: 54.955200751511484, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.0934070460785368, intercept_m: 0.016031958898242261, angle_deg: 47.554821858981498, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.1061806908660585, intercept_m: 0.016526809067924288, angle_deg: 47.88605782789417, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0120728204159275, intercept_m: 0.015311016124656778, angle_deg: 45.343781471836145, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 25, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.98273518150731698, intercept_m: 0.015702262631913932, angle_deg: 44.501105219185341, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0394590392770824, intercept_m: 0.015966076572578043, angle_deg: 46.10840881279583, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.0940508188272717, intercept_m: 0.016812537568940966, angle_deg: 47.571616659250196, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.2876478099195647, intercept_m: 0.018872210370667872, angle_deg: 52.166733836593949, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.99698902139467294, intercept_m: 0.015772912833157227, angle_deg: 44.913611825747651, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.3093117168595712, intercept_m: 0.01875130155413221, angle_deg: 52.628854006147421, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.0208298509202272, intercept_m: 0.015739646809575812, angle_deg: 45.590559507456526, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.93246831795821528, intercept_m: 0.014671882293086568, angle_deg: 42.998566696519958, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.2906000872198438, intercept_m: 0.018105579417011651, angle_deg: 52.230281256090457, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.93616285623223761, intercept_m: 0.014688366165632488, angle_deg: 43.111587362803789, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 15, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.2907113388210574, intercept_m: 0.017780740246592722, angle_deg: 52.232672382934524, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.1588866556882818, intercept_m: 0.016668337307259494, angle_deg: 49.209184248548929, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.5915749852287586, intercept_m: 0.021145616535323448, angle_deg: 57.858506778748698, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.0370942450967602, intercept_m: 0.015087151890431708, angle_deg: 46.043205944741928, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.3423484292720556, intercept_m: 0.01896261898049368, angle_deg: 53.315250228217067, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.1974424127585994, intercept_m: 0.015946536562463132, angle_deg: 50.13429634462117, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 17, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.3393753801968136, intercept_m: 0.018974209397431038, angle_deg: 53.254367928466891, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.0526855293913833, intercept_m: 0.01478716987983654, angle_deg: 46.470267033517779, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 20, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.4530077988462984, intercept_m: 0.020120710207332526, angle_deg: 55.46318019525463, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 27, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.0826955438757384, intercept_m: 0.015090894234656678, angle_deg: 47.273792746011324, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 26, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.4339471988165193, intercept_m: 0.019893636138589996, angle_deg: 55.10901605918334, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 25, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.0245198374383724, intercept_m: 0.014673273997537449, angle_deg: 45.693900097699675, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.6053054786894174, intercept_m: 0.021456776468858026, angle_deg: 58.07980167917929, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 13, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.0250692669517711, intercept_m: 0.014626915198224103, angle_deg: 45.709254664657081, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 19, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.6260868883652084, intercept_m: 0.021631052427080324, angle_deg: 58.40959479549376, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.0480885080399758, intercept_m: 0.014756850236520732, angle_deg: 46.345040698754318, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 8, iterations: 19, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.644212619949091, intercept_m: 0.021855766571391304, angle_deg: 58.692290320849061, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.1742188311920365, intercept_m: 0.016044839288820768, angle_deg: 49.58128760636604, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 6, iterations: 21, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.6440219458865128, intercept_m: 0.021817584223541357, angle_deg: 58.689340156061739, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 10, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.2704052978474825, intercept_m: 0.016357073228627124, angle_deg: 51.791934492704129, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.4254472093227863, intercept_m: 0.019254364144405105, angle_deg: 54.949026015487561, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.0538054177129248, intercept_m: 0.015567465554996987, angle_deg: 46.500686644815787, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.6465344724048172, intercept_m: 0.021851749039389714, angle_deg: 58.728174663684506, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.4820649409049771, intercept_m: 0.01919804563099637, angle_deg: 55.99111102550863, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.3423946602073609, intercept_m: 0.019211919933727881, angle_deg: 53.316195579395043, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 23, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.5283520922526501, intercept_m: 0.019204477160152118, angle_deg: 56.803296542247303, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 24, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.4117579636345998, intercept_m: 0.020053944103372315, angle_deg: 54.68865749478126, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.3329188436218755, intercept_m: 0.0180774177610903, angle_deg: 53.121551188919327, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.2044253946195376, intercept_m: 0.016749114990009362, angle_deg: 50.298119690687898, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.0263287639906906, intercept_m: 0.016074295564550947, angle_deg: 45.744421240350263, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.2331206998131303, intercept_m: 0.017035877075683648, angle_deg: 50.959654204112766, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.1201716602916532, intercept_m: 0.016912422637057011, angle_deg: 48.244062685869572, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.3974578758102396, intercept_m: 0.018142818280553887, angle_deg: 54.413055894276333, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.71665999761578525, intercept_m: 0.013805337886480716, angle_deg: 35.627654842378597, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 8, iterations: 18, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.3160038294404388, intercept_m: 0.017412119610026561, angle_deg: 52.769662193605555, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 25, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.70506059424019552, intercept_m: 0.013524331277813469, angle_deg: 35.1861556841585, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.7214440518172649, intercept_m: 0.021558522780276299, angle_deg: 59.847368760758116, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 19, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.54274478758417599, intercept_m: 0.011795098955138843, angle_deg: 28.490666179334298, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 16, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.7207009889497999, intercept_m: 0.022462711540471855, angle_deg: 59.836623330811783, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.47847165399847935, intercept_m: 0.010927044230763537, angle_deg: 25.569793232935226, r_min_m: 0.003375, r_max_m: 0.012375000000000001, n_points: 13, n_inliers: 13, iterations: 15, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.8832606070816188, intercept_m: 0.014463458718553085, angle_deg: 41.452892866056217, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.68686675028731969, intercept_m: 0.012771348070993296, angle_deg: 34.483878225525004, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 14, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.7732516984267677, intercept_m: 0.023233280437807553, angle_deg: 60.579795301808637, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.97184381653220453, intercept_m: 0.015338240686874021, angle_deg: 44.181922605839844, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.7732516984267677, intercept_m: 0.023233280437807553, angle_deg: 60.579795301808637, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 16, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.2024561086078129, intercept_m: 0.016818817458146083, angle_deg: 50.252033346476217, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
  profile:
    - [0.00037500000000000001, 0.010640551947133666]
    - [0.0011250000000000001, 0.010813743726589563]
    - [0.0018749999999999999, 0.010781365504306788]
    - [0.0026250000000000002, 0.010746597616040677]
    - [0.003375, 0.010274533211844168]
    - [0.0041250000000000002, 0.010441638815750484]
    - [0.004875, 0.0097235172918506124]
    - [0.0056249999999999998, 0.0095583182408542459]
    - [0.0063750000000000005, 0.0090099289115569744]
    - [0.0071250000000000003, 0.0085794720438057206]
    - [0.0078750000000000001, 0.0077509490408337696]
    - [0.0086250000000000007, 0.0075504898971956403]
    - [0.0093749999999999997, 0.0057613443806192287]
    - [0.010125, 0.0055382415923329971]
    - [0.010875000000000001, 0.0040858451886473697]
    - [0.011625, 0.0031193464333979927]
    - [0.012375000000000001, 0.0019655273915861861]
