ok: true
error: ""
angle_deg: 44.754773192943475
angle_std_deg: 5.4121744091028621
particles: 1000
simulated_time: 0.61902122807049953
wall_time: 37.029174869000002
steps: 90520
warnings:
  []
metrics:
  angle_of_repose_deg: 44.754773192943475
  angle_of_repose_std_deg: 5.4121744091028621
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.53315699320857324
  funnel_outlet_height_m: 0.01809596206324084
  kinetic_energy_per_particle_j: 7.8408272620145635e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.012318897360377012
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.01402988550288139
  profile_angle_deg: 43.242775703307657
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.61902122807049953
  steps: 90520
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 37.029174869000002
measurement:
  mean_deg: 44.754773192943475
  std_deg: 5.4121744091028621
  profile_angle_deg: 43.242775703307657
  d50_m: 0.0015
  apex_z_m: 0.012318897360377012
  pile_height_m: 0.012318897360377012
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0093188973603770126
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 29
  representative_azimuth_rad: 2.530727415391778
  side_angles_deg: [36.531541725178151, 44.160560909694304, 36.54137293829762, 45.966479360043671, 41.444219131127511, 42.348441555426113, 42.312749881007818, 46.068334891425614, 43.160292011252082, 48.000739959963411, 43.701967654845227, 47.371322305618172, 45.913113704247863, 45.014669005257922, 55.881542146787361, 43.516749069523527, 55.649681024397793, 40.514228982932885, 55.443856145247402, 40.261228960841713, 51.709311334233497, 41.36233624734205, 56.770353948601347, 35.944222966130837, 52.232298696495917, 41.669690674656664, 53.397363708669289, 44.853274158474356, 59.87643157963862, 44.487134500262542, 49.021240057883226, 41.410746457303084, 48.986353257984128, 45.93949578376607, 46.238233549936794, 40.529829129402756, 43.646291959144214, 39.993254890260367, 40.629523181497731, 40.469332952785678, 45.271854385062042, 41.921995013902361, 51.043241285548895, 39.077477303623816, 50.164465889124486, 38.070221175220205, 46.36317348672506, 37.763966669214888, 51.487655063938242, 39.5334843474933, 51.487655063938242, 42.03062536242421, 52.557426883906757, 39.687420417755312, 51.048121024043631, 40.501691401291573, 49.85643780740758, 40.582567063450966, 45.633443886236186, 43.337789581198592, 44.242686258898068, 44.047948188311302, 47.281055049423507, 41.237917539468725, 40.340963219514748, 43.10601247708572, 46.541529769657231, 39.233681632326658, 42.453130832503362, 36.23782687371795, 43.053828025707233, 38.176566516223716]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.74081335514605018, intercept_m: 0.012690094973047893, angle_deg: 36.531541725178151, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.9711191146982503, intercept_m: 0.014783017826217631, angle_deg: 44.160560909694304, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 8, iterations: 16, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.74107914369881422, intercept_m: 0.012643695451841372, angle_deg: 36.54137293829762, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 13, iterations: 10, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.0343186443854595, intercept_m: 0.01532427578856654, angle_deg: 45.966479360043671, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.8829911547922582, intercept_m: 0.013922689705200535, angle_deg: 41.444219131127511, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.91147666460212262, intercept_m: 0.01380579950039516, angle_deg: 42.348441555426113, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 18, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.91033684455791974, intercept_m: 0.014085021017252338, angle_deg: 42.312749881007818, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.0380049663952775, intercept_m: 0.015144621811010107, angle_deg: 46.068334891425614, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 25, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.93775917368411388, intercept_m: 0.014240384330592786, angle_deg: 43.160292011252082, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 8, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.1106413597950184, intercept_m: 0.015754602767473133, angle_deg: 48.000739959963411, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 24, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.9556864625022935, intercept_m: 0.014274554097241765, angle_deg: 43.701967654845227, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 7, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.0863999698425122, intercept_m: 0.0155815125896707, angle_deg: 47.371322305618172, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 17, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.0323926602714948, intercept_m: 0.015019281576043762, angle_deg: 45.913113704247863, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.0005121760192308, intercept_m: 0.014770190726684083, angle_deg: 45.014669005257922, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 19, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -1.4759693905726661, intercept_m: 0.018706988637698003, angle_deg: 55.881542146787361, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.94952029710200692, intercept_m: 0.014505284587881341, angle_deg: 43.516749069523527, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.4631831860771667, intercept_m: 0.019648852877251887, angle_deg: 55.649681024397793, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 28, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.85451027364990262, intercept_m: 0.013121834274567146, angle_deg: 40.514228982932885, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 12, iterations: 16, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.4519589929713739, intercept_m: 0.019587194881170649, angle_deg: 55.443856145247402, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.84689898189356294, intercept_m: 0.012748608546737443, angle_deg: 40.261228960841713, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 11, iterations: 16, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.2666427809509622, intercept_m: 0.018145222455833086, angle_deg: 51.709311334233497, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 5, iterations: 18, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.88045098116092557, intercept_m: 0.013179538648794203, angle_deg: 41.36233624734205, r_min_m: 0.0041250000000000002, r_max_m: 0.013125, n_points: 13, n_inliers: 11, iterations: 15, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.5264358007537473, intercept_m: 0.020376677176421363, angle_deg: 56.770353948601347, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 5, iterations: 26, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.72505621400027165, intercept_m: 0.011712559075961816, angle_deg: 35.944222966130837, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 12, n_inliers: 9, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.2906939515778433, intercept_m: 0.018178124853675096, angle_deg: 52.232298696495917, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.89001901895494773, intercept_m: 0.013994393177046337, angle_deg: 41.669690674656664, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 25, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.3463717156289183, intercept_m: 0.01845485111164738, angle_deg: 53.397363708669289, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.99489137318988563, intercept_m: 0.014793539080298394, angle_deg: 44.853274158474356, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.723456196027557, intercept_m: 0.021691407464385571, angle_deg: 59.87643157963862, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 6, iterations: 21, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.98225597309480062, intercept_m: 0.01476640969889439, angle_deg: 44.487134500262542, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.1512300604006436, intercept_m: 0.015986044194870343, angle_deg: 49.021240057883226, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.88195199064770224, intercept_m: 0.014067744420478926, angle_deg: 41.410746457303084, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.1498151825422651, intercept_m: 0.015744389262607485, angle_deg: 48.986353257984128, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.0333443348551923, intercept_m: 0.01585483581506493, angle_deg: 45.93949578376607, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 14, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.0441842608327327, intercept_m: 0.015157859968372397, angle_deg: 46.238233549936794, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 8, iterations: 26, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.85498146830632793, intercept_m: 0.013883314984128514, angle_deg: 40.529829129402756, r_min_m: 0.004875, r_max_m: 0.014625000000000001, n_points: 14, n_inliers: 14, iterations: 16, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.95382895142317503, intercept_m: 0.014046011772671499, angle_deg: 43.646291959144214, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 15, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.83889903827696821, intercept_m: 0.01377253759604978, angle_deg: 39.993254890260367, r_min_m: 0.0056249999999999998, r_max_m: 0.014625000000000001, n_points: 13, n_inliers: 12, iterations: 16, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.85799786883088291, intercept_m: 0.012750365505943844, angle_deg: 40.629523181497731, r_min_m: 0.0041250000000000002, r_max_m: 0.012375000000000001, n_points: 12, n_inliers: 12, iterations: 13, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.85315543384686565, intercept_m: 0.013901902430006203, angle_deg: 40.469332952785678, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 11, iterations: 26, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.0095348201392289, intercept_m: 0.014286854624371216, angle_deg: 45.271854385062042, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 29, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.89794185732350806, intercept_m: 0.014192520009312853, angle_deg: 41.921995013902361, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 13, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.2368045372266772, intercept_m: 0.016323767249530868, angle_deg: 51.043241285548895, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 20, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.81202545071466581, intercept_m: 0.013205823600195454, angle_deg: 39.077477303623816, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 17, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.1987247940098618, intercept_m: 0.015729788972090479, angle_deg: 50.164465889124486, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 7, iterations: 22, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.78326121934214066, intercept_m: 0.012862364670350197, angle_deg: 38.070221175220205, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 12, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.0487528517809894, intercept_m: 0.014521473385219801, angle_deg: 46.36317348672506, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 7, iterations: 23, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.77467270590408943, intercept_m: 0.012816924372172718, angle_deg: 37.763966669214888, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 13, iterations: 14, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.2566164593453006, intercept_m: 0.01695295038695975, angle_deg: 51.487655063938242, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.82531839696791143, intercept_m: 0.013295167380940612, angle_deg: 39.5334843474933, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 7, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.2566164593453006, intercept_m: 0.01695295038695975, angle_deg: 51.487655063938242, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.90137236852141245, intercept_m: 0.013473032795847321, angle_deg: 42.03062536242421, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.3059334819522441, intercept_m: 0.017219960908093013, angle_deg: 52.557426883906757, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.8298451776775112, intercept_m: 0.013024830826101728, angle_deg: 39.687420417755312, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 10, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.2370200069190376, intercept_m: 0.016885061738132253, angle_deg: 51.048121024043631, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 5, iterations: 18, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.85413174112935752, intercept_m: 0.013184251354546418, angle_deg: 40.501691401291573, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 10, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.1857073098861772, intercept_m: 0.016424091645208621, angle_deg: 49.85643780740758, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 14, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.85657601743034906, intercept_m: 0.013081814324174969, angle_deg: 40.582567063450966, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 12, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.0223594730872194, intercept_m: 0.014949524276566156, angle_deg: 45.633443886236186, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 10, iterations: 12, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.9435983570507005, intercept_m: 0.013977850284765597, angle_deg: 43.337789581198592, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.97390811656677934, intercept_m: 0.014677288091537819, angle_deg: 44.242686258898068, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 20, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.96730734897191029, intercept_m: 0.014326303842050933, angle_deg: 44.047948188311302, r_min_m: 0.0056249999999999998, r_max_m: 0.013125, n_points: 11, n_inliers: 11, iterations: 10, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.0829709141761268, intercept_m: 0.016089692903125386, angle_deg: 47.281055049423507, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.87660346901738107, intercept_m: 0.013696088267537272, angle_deg: 41.237917539468725, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 9, iterations: 17, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.84929155500072473, intercept_m: 0.013485213086229873, angle_deg: 40.340963219514748, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 23, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.93598029884499812, intercept_m: 0.01381572275441755, angle_deg: 43.10601247708572, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 15, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.055311016757817, intercept_m: 0.015623770233165425, angle_deg: 46.541529769657231, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 9, iterations: 11, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.81655944813231374, intercept_m: 0.013183891759646214, angle_deg: 39.233681632326658, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 15, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.91482741751095298, intercept_m: 0.014425798122828895, angle_deg: 42.453130832503362, r_min_m: 0.0063750000000000005, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 25, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.73290370122338433, intercept_m: 0.012462744461638772, angle_deg: 36.23782687371795, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 13, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.93427305695162743, intercept_m: 0.014495934125970751, angle_deg: 43.053828025707233, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 12, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.7862603586383472, intercept_m: 0.012732705060973853, angle_deg: 38.176566516223716, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 12, converged: true}
  profile:
    - [0.00037500000000000001, 0.011553835712930767]
    - [0.0011250000000000001, 0.011329395428160534]
    - [0.0018749999999999999, 0.011072006460931181]
    - [0.0026250000000000002, 0.010772836135493702]
    - [0.003375, 0.010216403061924841]
    - [0.0041250000000000002, 0.010097074675117571]
    - [0.004875, 0.0096135308784196568]
    - [0.0056249999999999998, 0.0086240968917453489]
    - [0.0063750000000000005, 0.0082379561389566355]
    - [0.0071250000000000003, 0.0073025214077227134]
    - [0.0078750000000000001, 0.0072907315496569536]
    - [0.0086250000000000007, 0.0061881642164250458]
    - [0.0093749999999999997, 0.005749885274974444]
    - [0.010125, 0.0047023859861025259]
    - [0.010875000000000001, 0.0037035161169885378]
    - [0.011625, 0.0034123910040447852]
    - [0.012375000000000001, 0.0021828311699812449]
    - [0.013125, 0.0019572903227482855]
    - [0.013875, 0.001741818217777167]
    - [0.014625000000000001, 0.0015247533424063596]
