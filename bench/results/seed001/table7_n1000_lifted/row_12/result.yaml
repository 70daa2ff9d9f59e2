ok: true
error: ""
angle_deg: 45.604816060067343
angle_std_deg: 7.7828629110687446
particles: 1000
simulated_time: 0.48123908375732827
wall_time: 34.048354416000002
steps: 70372
warnings:
  - "measurement: 1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
metrics:
  angle_of_repose_deg: 45.604816060067343
  angle_of_repose_std_deg: 7.7828629110687446
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.42932117430635242
  funnel_outlet_height_m: 0.016792068076822278
  kinetic_energy_per_particle_j: 8.8426037926702321e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.011008872051547608
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.01266094717041759
  profile_angle_deg: 44.485466191671492
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 71
  simulated_time_s: 0.48123908375732827
  steps: 70372
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 34.048354416000002
measurement:
  mean_deg: 45.604816060067343
  std_deg: 7.7828629110687446
  profile_angle_deg: 44.485466191671492
  d50_m: 0.0015
  apex_z_m: 0.011008872051547608
  pile_height_m: 0.011008872051547608
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.0080088720515476067
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 71
  n_sides_skipped: 1
  representative_section: 4
  representative_azimuth_rad: 0.3490658503988659
  side_angles_deg: [38.429161670156631, 45.484023575006098, 39.239634044880617, 40.786592485925013, 41.499404102986176, 38.804849915389099, 48.126473820648599, 38.042374578963745, 49.904064577763442, 40.984928499295314, 56.813791090508239, 38.191655384137043, 61.31356591520553, 34.355259357631027, 44.077526713346359, 49.665469657582975, 43.236026214418573, 19.707272729637005, 43.480546961247164, 57.021473539381461, 46.356752939999431, 58.109884540424034, 49.304536537536109, 55.395300856350062, 42.849468428226636, 59.799972784558754, 44.071493966932842, 39.756305454621547, 46.153937605269121, 46.691046384697685, 48.006896516685849, 44.739400441910746, 47.987424580636961, 44.718536356483526, 41.69903186076219, 46.600475864042238, 55.501156728897833, 48.217469265073994, 54.547606717036224, 47.97388712027638, 35.34980877288006, 55.166727750463771, 49.986601168560789, 64.639343371547682, 40.149194668252107, 60.98396052168264, 44.79484505229474, 59.359264204152147, 40.522778310183213, 57.600628507971038, 46.078262673806115, 54.011883370198298, 46.566071890095678, 49.876221446042514, 40.566805361912913, 47.126731530995905, 39.989430772112136, 43.570449130595208, 41.28979428643003, 37.871506791011946, 40.539171215096346, 38.842132338196741, 44.475016472544318, 37.38651021134222, 41.974806794400202, 37.357160099954122, 40.571909205798399, 45.857485698600286, 40.828497756724623, 42.630603773831176, 34.333657332572066]
  warnings:
    - "1 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.79341926789649786, intercept_m: 0.013411283270500549, angle_deg: 38.429161670156631, r_min_m: 0.0078750000000000001, r_max_m: 0.014625000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.0170399657474449, intercept_m: 0.015220539345972344, angle_deg: 45.484023575006098, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.81673262215194398, intercept_m: 0.013586194509672699, angle_deg: 39.239634044880617, r_min_m: 0.0071250000000000003, r_max_m: 0.014625000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.86276857111993832, intercept_m: 0.014149928882621308, angle_deg: 40.786592485925013, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 15, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.88470672359258129, intercept_m: 0.014524331307082246, angle_deg: 41.499404102986176, r_min_m: 0.0063750000000000005, r_max_m: 0.014625000000000001, n_points: 11, n_inliers: 10, iterations: 16, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.80416001905473078, intercept_m: 0.013116231311406502, angle_deg: 38.804849915389099, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.1155547445048974, intercept_m: 0.016715742077953483, angle_deg: 48.126473820648599, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.78247733372846895, intercept_m: 0.012805962068798313, angle_deg: 38.042374578963745, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.1877091747569986, intercept_m: 0.017178454303742596, angle_deg: 49.904064577763442, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.86882502189126642, intercept_m: 0.013497923685622594, angle_deg: 40.984928499295314, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 9, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -1.5289632742395087, intercept_m: 0.02098107905139808, angle_deg: 56.813791090508239, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.78668660197485751, intercept_m: 0.012721903405133624, angle_deg: 38.191655384137043, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -1.8275645043022914, intercept_m: 0.024134996553235272, angle_deg: 61.31356591520553, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 19, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.68356793266569027, intercept_m: 0.011889886821562676, angle_deg: 34.355259357631027, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.96830713069995344, intercept_m: 0.014380481381975053, angle_deg: 44.077526713346359, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -1.1777199203186124, intercept_m: 0.01745325343193074, angle_deg: 49.665469657582975, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 23, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.94024645997686329, intercept_m: 0.014176549273935832, angle_deg: 43.236026214418573, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.35819504994472168, intercept_m: 0.0090151945610030485, angle_deg: 19.707272729637005, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 5, iterations: 29, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.94831950611136206, intercept_m: 0.014271230899395351, angle_deg: 43.480546961247164, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.5411291592058416, intercept_m: 0.020571161556180745, angle_deg: 57.021473539381461, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 4, iterations: 10, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.048517567265099, intercept_m: 0.01492146889891261, angle_deg: 46.356752939999431, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.6071851520245002, intercept_m: 0.021133748425635011, angle_deg: 58.109884540424034, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 3, iterations: 13, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.1627934718219173, intercept_m: 0.016267695060235843, angle_deg: 49.304536537536109, r_min_m: 0.0071250000000000003, r_max_m: 0.011625, n_points: 7, n_inliers: 7, iterations: 11, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.4493281991808253, intercept_m: 0.019918941656733823, angle_deg: 55.395300856350062, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 18, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.9276151736262177, intercept_m: 0.014190016281273466, angle_deg: 42.849468428226636, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 23, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.7181701510042096, intercept_m: 0.022675956435316488, angle_deg: 59.799972784558754, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.96810313712899676, intercept_m: 0.014579770799060889, angle_deg: 44.071493966932842, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.83187741223629508, intercept_m: 0.013878415078130722, angle_deg: 39.756305454621547, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -1.0411136086466086, intercept_m: 0.015568083854631092, angle_deg: 46.153937605269121, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 19, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.060842033554168, intercept_m: 0.016159421608669622, angle_deg: 46.691046384697685, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.1108813855004613, intercept_m: 0.016335011359528188, angle_deg: 48.006896516685849, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.99094448430566129, intercept_m: 0.015370220973697096, angle_deg: 44.739400441910746, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 7, iterations: 21, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.1101224289264686, intercept_m: 0.016027646406536453, angle_deg: 47.987424580636961, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 9, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.99022301585959871, intercept_m: 0.015280340772171322, angle_deg: 44.718536356483526, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 8, n_inliers: 5, iterations: 10, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.89093718980967496, intercept_m: 0.013320501666355889, angle_deg: 41.69903186076219, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.0574879436427949, intercept_m: 0.015526484286681399, angle_deg: 46.600475864042238, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.4550719598208046, intercept_m: 0.019753381727896344, angle_deg: 55.501156728897833, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 27, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.1191256621453503, intercept_m: 0.016086948852567014, angle_deg: 48.217469265073994, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 18, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.4044151505953884, intercept_m: 0.01879519528250145, angle_deg: 54.547606717036224, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 5, iterations: 15, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.1095951174716487, intercept_m: 0.016118490421299266, angle_deg: 47.97388712027638, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.70934540932600965, intercept_m: 0.012338613824513905, angle_deg: 35.34980877288006, r_min_m: 0.0078750000000000001, r_max_m: 0.012375000000000001, n_points: 7, n_inliers: 7, iterations: 14, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.4370300422321516, intercept_m: 0.019016382524978413, angle_deg: 55.166727750463771, r_min_m: 0.0078750000000000001, r_max_m: 0.011625, n_points: 6, n_inliers: 6, iterations: 10, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.1911877595760367, intercept_m: 0.017241037777834301, angle_deg: 49.986601168560789, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 6, iterations: 37, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -2.1097327210864298, intercept_m: 0.02633768490070448, angle_deg: 64.639343371547682, r_min_m: 0.0086250000000000007, r_max_m: 0.011625, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.84354669822327455, intercept_m: 0.013799599039397436, angle_deg: 40.149194668252107, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.8028573197319002, intercept_m: 0.023420878175834024, angle_deg: 60.98396052168264, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 9, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.99286426131112915, intercept_m: 0.015596155018409689, angle_deg: 44.79484505229474, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.6881671822107387, intercept_m: 0.022482505066083687, angle_deg: 59.359264204152147, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 6, iterations: 12, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.85476847466039696, intercept_m: 0.014024362026007313, angle_deg: 40.522778310183213, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.5757860673092188, intercept_m: 0.021399186884673752, angle_deg: 57.600628507971038, r_min_m: 0.0086250000000000007, r_max_m: 0.012375000000000001, n_points: 6, n_inliers: 4, iterations: 9, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.0383649968342488, intercept_m: 0.016076060369680383, angle_deg: 46.078262673806115, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.3769824074914683, intercept_m: 0.019605342544294652, angle_deg: 54.011883370198298, r_min_m: 0.0086250000000000007, r_max_m: 0.013125, n_points: 7, n_inliers: 6, iterations: 13, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.0562168022298959, intercept_m: 0.016314373526058138, angle_deg: 46.566071890095678, r_min_m: 0.0078750000000000001, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 15, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.1865383831271064, intercept_m: 0.017332233924741199, angle_deg: 49.876221446042514, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.85609919384125077, intercept_m: 0.013870913006939968, angle_deg: 40.566805361912913, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.0771355157057028, intercept_m: 0.016019114675175888, angle_deg: 47.126731530995905, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.83878533037937986, intercept_m: 0.013470532019613584, angle_deg: 39.989430772112136, r_min_m: 0.0071250000000000003, r_max_m: 0.013875, n_points: 9, n_inliers: 8, iterations: 33, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.95130413566525096, intercept_m: 0.014441821090229449, angle_deg: 43.570449130595208, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.87820591656707925, intercept_m: 0.013844999897155713, angle_deg: 41.28979428643003, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 7, iterations: 33, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.77768039045685222, intercept_m: 0.0130177395012886, angle_deg: 37.871506791011946, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 11, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.85526374638633851, intercept_m: 0.013660223624655146, angle_deg: 40.539171215096346, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.80523207221468951, intercept_m: 0.013414131242159266, angle_deg: 38.842132338196741, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.98184049955107333, intercept_m: 0.014419803396434363, angle_deg: 44.475016472544318, r_min_m: 0.0071250000000000003, r_max_m: 0.012375000000000001, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.76418473005357113, intercept_m: 0.013122563451196187, angle_deg: 37.38651021134222, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.89960817454055586, intercept_m: 0.013814505604973281, angle_deg: 41.974806794400202, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.76337364497369897, intercept_m: 0.013147991868723072, angle_deg: 37.357160099954122, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.85625357092550192, intercept_m: 0.013426083977048101, angle_deg: 40.571909205798399, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.0303889660365662, intercept_m: 0.01600701029195933, angle_deg: 45.857485698600286, r_min_m: 0.0078750000000000001, r_max_m: 0.013125, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.86404518258672958, intercept_m: 0.01351403214340695, angle_deg: 40.828497756724623, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.92053340730160749, intercept_m: 0.014523494640485617, angle_deg: 42.630603773831176, r_min_m: 0.0071250000000000003, r_max_m: 0.013125, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.68301487739763456, intercept_m: 0.012257746288857002, angle_deg: 34.333657332572066, r_min_m: 0.0063750000000000005, r_max_m: 0.013125, n_points: 10, n_inliers: 10, iterations: 18, converged: true}
  profile:
    - [0.00037500000000000001, 0.0097545581157337351]
    - [0.0011250000000000001, 0.0097279322470357824]
    - [0.0018749999999999999, 0.0098814348011741857]
    - [0.0026250000000000002, 0.0097534979405178805]
    - [0.003375, 0.0099402360661753533]
    - [0.0041250000000000002, 0.010064238568247274]
    - [0.004875, 0.0094203133509400041]
    - [0.0056249999999999998, 0.0089317484600721642]
    - [0.0063750000000000005, 0.0087815768498203869]
    - [0.0071250000000000003, 0.007845181741991553]
    - [0.0078750000000000001, 0.00687317385463643]
    - [0.0086250000000000007, 0.006659449981949183]
    - [0.0093749999999999997, 0.0060997004715593484]
    - [0.010125, 0.0054154072724584938]
    - [0.010875000000000001, 0.0042429030578057187]
    - [0.011625, 0.0035042552499870922]
    - [0.012375000000000001, 0.0025721520635886802]
    - [0.013125, 0.0020815050913930979]
