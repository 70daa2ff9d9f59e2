ok: true
error: ""
angle_deg: 54.67631760841423
angle_std_deg: 6.9801620661278951
particles: 1000
simulated_time: 0.50120751046925183
wall_time: 140.12950243399999
steps: 73292
warnings:
  - "measurement: 2 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 2 side fits reached opt.max_iterations = 50 without converging"
metrics:
  angle_of_repose_deg: 54.67631760841423
  angle_of_repose_std_deg: 6.9801620661278951
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.44329907300469207
  funnel_outlet_height_m: 0.018206658573593368
  kinetic_energy_per_particle_j: 7.0440703464456708e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.012290370384849531
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.011963928598569512
  profile_angle_deg: 49.775651328400301
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 70
  simulated_time_s: 0.50120751046925183
  steps: 73292
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 140.12950243399999
measurement:
  mean_deg: 54.67631760841423
  std_deg: 6.9801620661278951
  profile_angle_deg: 49.775651328400301
  d50_m: 0.0015
  apex_z_m: 0.012290370384849531
  pile_height_m: 0.012290370384849531
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0092903703848495299
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 70
  n_sides_skipped: 2
  representative_section: 10
  representative_azimuth_rad: 0.87266462599716477
  side_angles_deg: [67.04893525056589, 60.363230009946179, 56.723799319976422, 65.53668525168689, 54.589432693846746, 65.580516639184182, 46.689513653750353, 68.479333511898844, 42.409074323945937, 69.335941280472824, 49.543792063909201, 68.178051838729701, 51.87166623517119, 59.842687111800636, 44.857234023127127, 62.391560285486598, 51.501883669050478, 58.01616662238029, 55.330068985121045, 59.110454435868505, 50.63746729389171, 59.110454435868505, 52.715840220559507, 52.107626386154358, 52.527905588213869, 46.241130104725656, 51.424609085848182, 50.727780024122509, 58.136548671303451, 45.312134361872424, 48.956816943566892, 47.873041895506567, 51.171954757777939, 54.938172658682873, 50.919010766520586, 54.181160489196223, 50.912828247594767, 54.491780687458906, 37.19378812501315, 55.426672953136851, 43.935936400839871, 43.935936400839871, 59.218837012657147, 40.165616393100521, 56.75333256463658, 44.633026744659794, 64.104195526640709, 55.49404307877623, 58.834798725978594, 43.723671390278597, 53.453923820966523, 49.499616556994972, 56.620223627171576, 55.599619613008528, 56.879713339461567, 60.94359145206225, 53.597355849383263, 61.288012544147008, 48.181712678500098, 58.41818639658122, 53.24172953125013, 61.696272564773956, 58.54750813725105, 54.682079994451115, 55.824028407840075, 62.390762129643427, 55.754326762447299, 62.020685412653187, 61.488132409770387, 54.008606219296247]
  warnings:
    - "2 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 2 side fits reached opt.max_iterations = 50 without converging
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -2.3614579126659887, intercept_m: 0.028233581721152239, angle_deg: 67.04893525056589, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.7576909293264835, intercept_m: 0.021166130301482164, angle_deg: 60.363230009946179, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.523733416716393, intercept_m: 0.019451143664852809, angle_deg: 56.723799319976422, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 33, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -2.1980281578640719, intercept_m: 0.026226172505176303, angle_deg: 65.53668525168689, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.40658721963445, intercept_m: 0.018496363308761095, angle_deg: 54.589432693846746, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -2.2024966500646133, intercept_m: 0.026271064009155257, angle_deg: 65.580516639184182, r_min_m: 0.0078750000000000001, r_max_m: 0.010875000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.0607851785431248, intercept_m: 0.015776634968074001, angle_deg: 46.689513653750353, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 6, iterations: 20, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -2.5359650498865673, intercept_m: 0.030683329075866086, angle_deg: 68.479333511898844, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.91341595343992299, intercept_m: 0.014676078903852061, angle_deg: 42.409074323945937, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -2.6514521393827177, intercept_m: 0.032504841457592852, angle_deg: 69.335941280472824, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.1726632970359436, intercept_m: 0.016686992654382067, angle_deg: 49.543792063909201, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -2.4974034374623919, intercept_m: 0.031193080722969609, angle_deg: 68.178051838729701, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.2740492381261408, intercept_m: 0.01773687407049437, angle_deg: 51.87166623517119, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.7211202496824485, intercept_m: 0.022795785294073546, angle_deg: 59.842687111800636, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.99502890366086061, intercept_m: 0.015215000238363828, angle_deg: 44.857234023127127, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.912137511719664, intercept_m: 0.024951593759967475, angle_deg: 62.391560285486598, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 6, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.2572571389436036, intercept_m: 0.017910688575260236, angle_deg: 51.501883669050478, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 29, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.6013397774825184, intercept_m: 0.021618019877141671, angle_deg: 58.01616662238029, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 8, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.4458040002519332, intercept_m: 0.01996625532541111, angle_deg: 55.330068985121045, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 5, iterations: 11, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.6715703299799978, intercept_m: 0.020950263480625408, angle_deg: 59.110454435868505, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.2190443391606938, intercept_m: 0.017632543821870617, angle_deg: 50.63746729389171, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.6715703299799978, intercept_m: 0.020950263480625408, angle_deg: 59.110454435868505, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.3134407624034237, intercept_m: 0.018858564909914163, angle_deg: 52.715840220559507, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.2849093635926487, intercept_m: 0.017723671986388162, angle_deg: 52.107626386154358, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.3045404464861365, intercept_m: 0.018515468799478477, angle_deg: 52.527905588213869, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 6, iterations: 50, converged: false}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.0442899413615523, intercept_m: 0.015631864205275105, angle_deg: 46.241130104725656, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.2537824552395103, intercept_m: 0.018221846041572964, angle_deg: 51.424609085848182, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 8, iterations: 20, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.2229705643537965, intercept_m: 0.016789195022416339, angle_deg: 50.727780024122509, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 7, iterations: 20, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.6088538661302807, intercept_m: 0.021709660469001409, angle_deg: 58.136548671303451, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.010955335196958, intercept_m: 0.014287959581971934, angle_deg: 45.312134361872424, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 21, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.1486188481259969, intercept_m: 0.0170003301178198, angle_deg: 48.956816943566892, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 50, converged: false}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.1056756724912344, intercept_m: 0.014692448939591806, angle_deg: 47.873041895506567, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.2425032527272111, intercept_m: 0.018095666048433351, angle_deg: 51.171954757777939, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 7, iterations: 23, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.4248730412509123, intercept_m: 0.017503420804346116, angle_deg: 54.938172658682873, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.231334254264923, intercept_m: 0.017917904815950375, angle_deg: 50.919010766520586, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 20, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.3855736888043888, intercept_m: 0.017073836570403792, angle_deg: 54.181160489196223, r_min_m: 0.0056249999999999998, r_max_m: 0.0093749999999999997, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.2310627807110852, intercept_m: 0.017853135416906779, angle_deg: 50.912828247594767, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.4015229728577487, intercept_m: 0.017461599056358506, angle_deg: 54.491780687458906, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 5, iterations: 8, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.7588704452816295, intercept_m: 0.012964284086614351, angle_deg: 37.19378812501315, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.4510272438247036, intercept_m: 0.017936767603117389, angle_deg: 55.426672953136851, r_min_m: 0.0063750000000000005, r_max_m: 0.0093749999999999997, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.96353027495579036, intercept_m: 0.015576553473230829, angle_deg: 43.935936400839871, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.96353027495579036, intercept_m: 0.015576553473230829, angle_deg: 43.935936400839871, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 16, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.6787702383315113, intercept_m: 0.019639199941793774, angle_deg: 59.218837012657147, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 6, iterations: 41, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.8440373756634163, intercept_m: 0.014469710812447493, angle_deg: 40.165616393100521, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.5254469735584089, intercept_m: 0.018175380078439995, angle_deg: 56.75333256463658, r_min_m: 0.0063750000000000005, r_max_m: 0.010875000000000001, n_points: 7, n_inliers: 5, iterations: 11, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.98727156703635532, intercept_m: 0.016328276705228528, angle_deg: 44.633026744659794, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -2.0598025669569138, intercept_m: 0.023440083286195741, angle_deg: 64.104195526640709, r_min_m: 0.0071250000000000003, r_max_m: 0.010125, n_points: 5, n_inliers: 4, iterations: 12, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.4546850044481077, intercept_m: 0.021403833806935738, angle_deg: 55.49404307877623, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 16, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.6534617993101846, intercept_m: 0.020283939484546508, angle_deg: 58.834798725978594, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 15, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.95641150006567144, intercept_m: 0.015934905096642631, angle_deg: 43.723671390278597, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 10, n_inliers: 9, iterations: 23, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.3491520138164126, intercept_m: 0.018665931812248911, angle_deg: 53.453923820966523, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 4, iterations: 11, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.1708336994365898, intercept_m: 0.018404896064313652, angle_deg: 49.499616556994972, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 23, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.5177450308767044, intercept_m: 0.020437265753067792, angle_deg: 56.620223627171576, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 12, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.4604423661062267, intercept_m: 0.020880091714591428, angle_deg: 55.599619613008528, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 7, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.5328103016000556, intercept_m: 0.020525534497729824, angle_deg: 56.879713339461567, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -1.7998664748163715, intercept_m: 0.024826405993063169, angle_deg: 60.94359145206225, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.3562359610822161, intercept_m: 0.018766933599166813, angle_deg: 53.597355849383263, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 4, iterations: 15, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.8256304855109726, intercept_m: 0.025042843531270436, angle_deg: 61.288012544147008, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 13, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.117720961019296, intercept_m: 0.016044928808182896, angle_deg: 48.181712678500098, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.6266334695154558, intercept_m: 0.022956623427544513, angle_deg: 58.41818639658122, r_min_m: 0.0093749999999999997, r_max_m: 0.012375000000000001, n_points: 5, n_inliers: 5, iterations: 10, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.338759273331001, intercept_m: 0.017840206495864562, angle_deg: 53.24172953125013, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.8569121312062766, intercept_m: 0.025576051585235255, angle_deg: 61.696272564773956, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -1.6348930154259889, intercept_m: 0.020537107886161216, angle_deg: 58.54750813725105, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 15, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.4114144188413507, intercept_m: 0.020723272072680057, angle_deg: 54.682079994451115, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 6, n_inliers: 6, iterations: 14, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.4727835326689933, intercept_m: 0.018789528286032104, angle_deg: 55.824028407840075, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.9120726495249383, intercept_m: 0.024916008945396837, angle_deg: 62.390762129643427, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 4, iterations: 25, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.4689351526677383, intercept_m: 0.018742922083336444, angle_deg: 55.754326762447299, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 6, iterations: 11, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.8823656126285651, intercept_m: 0.024497254801995941, angle_deg: 62.020685412653187, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.8408614996049877, intercept_m: 0.021676778905181045, angle_deg: 61.488132409770387, r_min_m: 0.0071250000000000003, r_max_m: 0.010875000000000001, n_points: 6, n_inliers: 5, iterations: 40, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.3768167732049326, intercept_m: 0.018211535165435489, angle_deg: 54.008606219296247, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
  profile:
    - [0.00037500000000000001, 0.011315981666027842]
    - [0.0011250000000000001, 0.011109962857661233]
    - [0.0018749999999999999, 0.011377648462838412]
    - [0.0026250000000000002, 0.011400291904502945]
    - [0.003375, 0.011567556469043517]
    - [0.0041250000000000002, 0.010849717057238445]
    - [0.004875, 0.010778017246749729]
    - [0.0056249999999999998, 0.009501292419679494]
    - [0.0063750000000000005, 0.0095990711436574339]
    - [0.0071250000000000003, 0.0086544377001317556]
    - [0.0078750000000000001, 0.0081046747361324164]
    - [0.0086250000000000007, 0.0069528753249805597]
    - [0.0093749999999999997, 0.0062398058550346856]
    - [0.010125, 0.0051391821267491979]
    - [0.010875000000000001, 0.0036287507786669768]
    - [0.011625, 0.0030926785288484145]
    - [0.012375000000000001, 0.002554628005510018]
    - [0.013125, 0.0022905247025239539]
