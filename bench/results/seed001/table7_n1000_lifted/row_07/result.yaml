ok: true
error: ""
angle_deg: 41.576935534328442
angle_std_deg: 5.4361742210109663
particles: 1000
simulated_time: 0.44529591567588345
wall_time: 129.01285131399999
steps: 65116
warnings:
  - "measurement: 2 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 41.576935534328442
  angle_of_repose_std_deg: 5.4361742210109663
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.39936853423848173
  funnel_outlet_height_m: 0.015948273355563768
  kinetic_energy_per_particle_j: 7.670998109120071e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.010703328598963249
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.012433245115045122
  profile_angle_deg: 41.428999089910256
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.44529591567588345
  steps: 65116
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 129.01285131399999
measurement:
  mean_deg: 41.576935534328442
  std_deg: 5.4361742210109663
  profile_angle_deg: 41.428999089910256
  d50_m: 0.0015
  apex_z_m: 0.010703328598963249
  pile_height_m: 0.010703328598963249
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0077033285989632485
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 24
  representative_azimuth_rad: 2.0943951023931953
  side_angles_deg: [36.763818636420524, 33.404631909872172, 35.36578391629601, 36.216043164039682, 42.346336214301814, 43.660290000542815, 46.612938870379622, 44.483359278601547, 47.259866920128076, 38.121919849383985, 43.273370403677248, 33.014208442583652, 44.753944736861357, 45.117817227511217, 45.109175557055032, 45.883239499225056, 40.123189402935935, 46.265926942875545, 44.623717905734196, 43.99464421817401, 45.921833462976956, 45.940083918549952, 47.516017852302461, 45.927050195512727, 48.100294844384628, 46.091666068484592, 49.643903058166096, 50.639463644531091, 39.586385592823383, 38.260076069304809, 46.52611626081228, 40.692385363271235, 43.572196965796316, 38.166921364614055, 44.689299996548513, 43.794379037477555, 41.3583141833195, 46.462640085978187, 38.98994577376488, 46.420267967472228, 40.759955354183433, 50.483974874280605, 45.765141705590963, 44.576413422437284, 45.645760988130128, 43.95959008155701, 39.498696509795792, 41.696207739160833, 40.063823462575741, 41.774064394814793, 34.998255187517159, 42.503683610047602, 32.853662662629382, 39.77251066281584, 34.730835691888949, 42.995786496999287, 35.05263820373581, 41.349380725538367, 40.425133039956833, 40.931919188384448, 46.161571621141611, 21.718230878698595, 45.723483146128103, 28.087824582102741, 46.05093729682531, 30.391168261771838, 45.522590204983807, 35.056612377260841, 34.648560597626165, 41.647175455165403, 35.935631013518545, 38.064674231691484]
  warnings:
    - 2 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.74711115184854493, intercept_m: 0.012793669746442084, angle_deg: 36.763818636420524, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 17, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.65949450669742848, intercept_m: 0.011450981649686472, angle_deg: 33.404631909872172, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.7097646046308852, intercept_m: 0.012300833470558659, angle_deg: 35.36578391629601, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 19, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.7323194442990435, intercept_m: 0.012203468469316045, angle_deg: 36.216043164039682, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 16, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.91140939424100043, intercept_m: 0.013714187400232926, angle_deg: 42.346336214301814, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.95429564455077587, intercept_m: 0.014418989943161346, angle_deg: 43.660290000542815, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 35, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.057948819141187, intercept_m: 0.015073108828962378, angle_deg: 46.612938870379622, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.98212651894110203, intercept_m: 0.014642666131105557, angle_deg: 44.483359278601547, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 31, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.0821677190627024, intercept_m: 0.015255676759698853, angle_deg: 47.259866920128076, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.78471812826786269, intercept_m: 0.012749921305568032, angle_deg: 38.121919849383985, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.94147520624069181, intercept_m: 0.014083820648157833, angle_deg: 43.273370403677248, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.64976021648837079, intercept_m: 0.011397505756078397, angle_deg: 33.014208442583652, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.9914477259800939, intercept_m: 0.014627114816749012, angle_deg: 44.753944736861357, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.004121077044448, intercept_m: 0.014348155332575016, angle_deg: 45.117817227511217, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.0038182260140487, intercept_m: 0.014773719658939517, angle_deg: 45.109175557055032, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.0313161068205834, intercept_m: 0.014670447302628679, angle_deg: 45.883239499225056, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.84277015189820825, intercept_m: 0.013607894497400855, angle_deg: 40.123189402935935, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.0451951085803197, intercept_m: 0.014885798468822495, angle_deg: 46.265926942875545, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.9869507883614046, intercept_m: 0.01504011935283985, angle_deg: 44.623717905734196, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.96550814356655323, intercept_m: 0.01435376634881734, angle_deg: 43.99464421817401, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.0327071059484612, intercept_m: 0.015832725711776539, angle_deg: 45.921833462976956, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.0333655608219041, intercept_m: 0.015164836931961601, angle_deg: 45.940083918549952, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 15, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.0919212005201835, intercept_m: 0.016706632400416099, angle_deg: 47.516017852302461, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 8, n_inliers: 6, iterations: 24, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.0328952752691387, intercept_m: 0.015161998610675784, angle_deg: 45.927050195512727, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 15, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.1145297510730081, intercept_m: 0.016499126954070579, angle_deg: 48.100294844384628, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.0388512757264836, intercept_m: 0.015319132561196045, angle_deg: 46.091666068484592, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.1768218229949896, intercept_m: 0.016959339148180801, angle_deg: 49.643903058166096, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.2191309646765434, intercept_m: 0.016994862320103703, angle_deg: 50.639463644531091, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.82687178886594503, intercept_m: 0.012776421884783482, angle_deg: 39.586385592823383, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 23, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.78862162755141896, intercept_m: 0.013135918373863563, angle_deg: 38.260076069304809, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 17, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.0547425630142842, intercept_m: 0.015550621658493392, angle_deg: 46.52611626081228, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.85990449628155463, intercept_m: 0.013717676899569197, angle_deg: 40.692385363271235, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 22, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.95136224966573424, intercept_m: 0.014470008182910705, angle_deg: 43.572196965796316, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 6, iterations: 21, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.78598798656015112, intercept_m: 0.013221678669302522, angle_deg: 38.166921364614055, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 21, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.98921291371528797, intercept_m: 0.014692843996672077, angle_deg: 44.689299996548513, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.95877721719839093, intercept_m: 0.014819279321531259, angle_deg: 43.794379037477555, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.88032637333732622, intercept_m: 0.013845885313569221, angle_deg: 41.3583141833195, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.0524049420132413, intercept_m: 0.015722766008125645, angle_deg: 46.462640085978187, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.80949352450544232, intercept_m: 0.013150769892360777, angle_deg: 38.98994577376488, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.0508475465449598, intercept_m: 0.015794653718895137, angle_deg: 46.420267967472228, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.86195792892504397, intercept_m: 0.013961564643692153, angle_deg: 40.759955354183433, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 23, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.2124059525424826, intercept_m: 0.01761598925026335, angle_deg: 50.483974874280605, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 5, iterations: 22, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.0270716141995873, intercept_m: 0.01528175540733694, angle_deg: 45.765141705590963, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.98532228376747155, intercept_m: 0.015367718865444066, angle_deg: 44.576413422437284, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.0227992385960016, intercept_m: 0.015419335903644178, angle_deg: 45.645760988130128, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.96432669817619743, intercept_m: 0.015197678413057887, angle_deg: 43.95959008155701, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.82429817688679696, intercept_m: 0.01346787417888775, angle_deg: 39.498696509795792, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 25, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.89084877841899623, intercept_m: 0.01448417091653236, angle_deg: 41.696207739160833, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 26, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.84099964211155598, intercept_m: 0.013489215076977257, angle_deg: 40.063823462575741, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.89328899187483546, intercept_m: 0.014507050562707437, angle_deg: 41.774064394814793, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 31, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.70016215577118235, intercept_m: 0.011983919563204508, angle_deg: 34.998255187517159, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 23, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.91644945497568908, intercept_m: 0.014760434079618818, angle_deg: 42.503683610047602, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 31, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.6457824020000632, intercept_m: 0.011403205426997848, angle_deg: 32.853662662629382, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.83235608607028, intercept_m: 0.013633663714333636, angle_deg: 39.77251066281584, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.69322934895178312, intercept_m: 0.011738966190526062, angle_deg: 34.730835691888949, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.93237760726355812, intercept_m: 0.01487321425029871, angle_deg: 42.995786496999287, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.70157756474187216, intercept_m: 0.011674755166754366, angle_deg: 35.05263820373581, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 6, iterations: 20, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.88004966039158206, intercept_m: 0.014175947540073697, angle_deg: 41.349380725538367, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.8518233693700521, intercept_m: 0.013102173422229843, angle_deg: 40.425133039956833, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 16, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.86720275462352481, intercept_m: 0.014072923325095245, angle_deg: 40.931919188384448, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.0413913056594646, intercept_m: 0.014957515274521504, angle_deg: 46.161571621141611, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.39831695709220544, intercept_m: 0.0097709027616138342, angle_deg: 21.718230878698595, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 24, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.0255786714994466, intercept_m: 0.014622160364235182, angle_deg: 45.723483146128103, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.53367721848790939, intercept_m: 0.010999850126744742, angle_deg: 28.087824582102741, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 24, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.0373743558818072, intercept_m: 0.014774039479545319, angle_deg: 46.05093729682531, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 17, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.58648933315950103, intercept_m: 0.011506340428064943, angle_deg: 30.391168261771838, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 28, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.0184102685393677, intercept_m: 0.014628355995552764, angle_deg: 45.522590204983807, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.70168107314033357, intercept_m: 0.012411542882862531, angle_deg: 35.056612377260841, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.69110541018184712, intercept_m: 0.011599307703169168, angle_deg: 34.648560597626165, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 50, converged: false}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.8893150197759343, intercept_m: 0.014543058530076914, angle_deg: 41.647175455165403, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.72482744718469327, intercept_m: 0.011967491173716909, angle_deg: 35.935631013518545, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.78310502451353192, intercept_m: 0.013248005758072782, angle_deg: 38.064674231691484, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
  profile:
    - [0.00037500000000000001, 0.0091541228170767194]
    - [0.0011250000000000001, 0.009279304839942085]
    - [0.0018749999999999999, 0.0092506512964774523]
    - [0.0026250000000000002, 0.0089436380359601067]
    - [0.003375, 0.0090768370670088402]
    - [0.0041250000000000002, 0.0085958048212762869]
    - [0.004875, 0.0086146105813618753]
    - [0.0056249999999999998, 0.0082594492458541325]
    - [0.0063750000000000005, 0.0076719338053900261]
    - [0.0071250000000000003, 0.0074879563146045174]
    - [0.0078750000000000001, 0.0069466021913983577]
    - [0.0086250000000000007, 0.005963494900210144]
    - [0.0093749999999999997, 0.0056722465672456642]
    - [0.010125, 0.0049971960077770808]
    - [0.010875000000000001, 0.0045180346460277259]
    - [0.011625, 0.0037926523453072594]
    - [0.012375000000000001, 0.0027040522977239551]
    - [0.013125, 0.0021314453133119177]
