ok: true
error: ""
angle_deg: 56.659075345306547
angle_std_deg: 5.1460699736902704
particles: 1000
simulated_time: 0.6909075642339727
wall_time: 60.898221829000001
steps: 101032
warnings:
  []
metrics:
  angle_of_repose_deg: 56.659075345306547
  angle_of_repose_std_deg: 5.1460699736902704
  crop_bottom_m: 0.0015
  crop_reduced: 0
  crop_top_m: 0.0030000000000000001
  discharge_end_time_s: 0.59905280135842365
  funnel_outlet_height_m: 0.0203714749249004
  kinetic_energy_per_particle_j: 9.2838944481762513e-10
  particles_in_funnel: 0
  particles_in_pile: 1000
  particles_lost: 0
  pile_height_m: 0.014996469117548889
  pile_mass_kg: 0.0051247230161682806
  pile_radius_m: 0.01284176612843816
  profile_angle_deg: 56.622974759497524
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 0.6909075642339727
  steps: 101032
  terminated_on_ke: 1
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 60.898221829000001
measurement:
  mean_deg: 56.659075345306547
  std_deg: 5.1460699736902704
  profile_angle_deg: 56.622974759497524
  d50_m: 0.0015
  apex_z_m: 0.014996469117548889
  pile_height_m: 0.014996469117548889
  crop_top_m: 0.0030000000000000001
  crop_bottom_m: 0.0015
  fit_z_min_m: 0.0015
  fit_z_max_m: 0.01199646911754889
  crop_reduced: false
  n_particles: 1000
  n_particles_above_plate: 1000
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 13
  representative_azimuth_rad: 1.1344640137963142
  side_angles_deg: [57.913980570212566, 54.252869473179445, 56.775314892288755, 54.594410626313433, 55.745007066706911, 54.027828280518172, 55.596041085299383, 51.990835465695369, 58.675817126307038, 53.770836290700331, 66.189989208285425, 53.51787707495307, 68.693668888599078, 56.752010355862289, 68.032050673834718, 58.813525178848096, 65.705757677271563, 57.042775633549979, 62.730006119375915, 47.408765010577156, 60.486478374549598, 47.907613828934018, 59.37014084575631, 49.724428561112084, 57.573047198503943, 51.774505029335167, 54.991553028769587, 57.904564984273499, 54.418521674180553, 44.355835110519713, 56.466730860578721, 46.160085469173694, 53.433762582071793, 50.08783581296737, 54.581741758125588, 50.19086944155184, 56.928117840653655, 48.86998947629035, 53.505377042146463, 54.391257779816705, 53.030852591833209, 52.963312346377521, 55.59892737442793, 54.844619811474196, 52.767628136912627, 56.80144133577496, 50.306844622687244, 62.357872972792698, 53.102639148745574, 62.146158361861389, 48.228875689557839, 62.031960533666172, 53.435219047352568, 61.841226436990944, 54.948328015293811, 61.564387498863077, 54.948328015293811, 63.691729371361021, 56.190155250133159, 60.402081069662017, 60.812774862749791, 60.261083565806629, 63.096468903642297, 60.263462538841665, 63.667743626110031, 60.128193371580835, 60.859476545348919, 62.957566379236717, 60.980445320473251, 59.289632743239444, 58.10490546259016, 56.477260513699242]
  warnings:
    []
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -1.5950010248006614, intercept_m: 0.020115556936568371, angle_deg: 57.913980570212566, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -1.3892343555330637, intercept_m: 0.018645637999864045, angle_deg: 54.252869473179445, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 7, iterations: 13, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -1.5267241667966809, intercept_m: 0.01941332680681937, angle_deg: 56.775314892288755, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -1.4068460261723408, intercept_m: 0.018663527844240101, angle_deg: 54.594410626313433, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 8, iterations: 19, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -1.4684216343851242, intercept_m: 0.019034413723901918, angle_deg: 55.745007066706911, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -1.3777886701592197, intercept_m: 0.018398004576637438, angle_deg: 54.027828280518172, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 20, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -1.4602467126380316, intercept_m: 0.019110397917451973, angle_deg: 55.596041085299383, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 13, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -1.2795197269603475, intercept_m: 0.017358199011209646, angle_deg: 51.990835465695369, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 18, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -1.643148342905985, intercept_m: 0.020700342944042723, angle_deg: 58.675817126307038, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -1.3648685128066897, intercept_m: 0.018248994392221021, angle_deg: 53.770836290700331, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 9, iterations: 25, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -2.2662310324282022, intercept_m: 0.025832609379810838, angle_deg: 66.189989208285425, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 37, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -1.3523046679266957, intercept_m: 0.018030667680356851, angle_deg: 53.51787707495307, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -2.5640301860799042, intercept_m: 0.027973659556375759, angle_deg: 68.693668888599078, r_min_m: 0.0063750000000000005, r_max_m: 0.010125, n_points: 6, n_inliers: 5, iterations: 20, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -1.5253701996924411, intercept_m: 0.01991458762582023, angle_deg: 56.752010355862289, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 40, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -2.4790786229331476, intercept_m: 0.027281079730647171, angle_deg: 68.032050673834718, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 6, iterations: 16, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -1.6520762639368374, intercept_m: 0.020056253101896047, angle_deg: 58.813525178848096, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -2.2153480396944873, intercept_m: 0.025307825462391145, angle_deg: 65.705757677271563, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 7, iterations: 15, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -1.5423847049910742, intercept_m: 0.019933757844241513, angle_deg: 57.042775633549979, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 28, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -1.9399566103888886, intercept_m: 0.023022228244315001, angle_deg: 62.730006119375915, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -1.0878257821159467, intercept_m: 0.017232917064412195, angle_deg: 47.408765010577156, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 10, iterations: 22, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -1.7665211625906712, intercept_m: 0.022315427564987653, angle_deg: 60.486478374549598, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -1.1070176225401891, intercept_m: 0.017291867940404639, angle_deg: 47.907613828934018, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 13, n_inliers: 12, iterations: 16, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -1.6888982569742044, intercept_m: 0.021481628798247318, angle_deg: 59.37014084575631, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -1.1801792139568397, intercept_m: 0.01813902679005356, angle_deg: 49.724428561112084, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 11, iterations: 15, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -1.574110626351316, intercept_m: 0.02058405750107372, angle_deg: 57.573047198503943, r_min_m: 0.004875, r_max_m: 0.011625, n_points: 10, n_inliers: 10, iterations: 10, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -1.2696104436309781, intercept_m: 0.018898627439685862, angle_deg: 51.774505029335167, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -1.4276999795713508, intercept_m: 0.01946764709208729, angle_deg: 54.991553028769587, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 7, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -1.5944187766979863, intercept_m: 0.021936169977377226, angle_deg: 57.904564984273499, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -1.3977396066952201, intercept_m: 0.019419934895826146, angle_deg: 54.418521674180553, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 8, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.97776346744395992, intercept_m: 0.016553071310097461, angle_deg: 44.355835110519713, r_min_m: 0.004875, r_max_m: 0.015375, n_points: 11, n_inliers: 8, iterations: 29, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -1.5089307892849482, intercept_m: 0.020221843223735856, angle_deg: 56.466730860578721, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -1.0413372389557445, intercept_m: 0.017001503980844296, angle_deg: 46.160085469173694, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 11, iterations: 11, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -1.3481601087703967, intercept_m: 0.018993364750692153, angle_deg: 53.433762582071793, r_min_m: 0.004875, r_max_m: 0.013125, n_points: 12, n_inliers: 12, iterations: 11, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -1.195470729152555, intercept_m: 0.018575817852737323, angle_deg: 50.08783581296737, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 17, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -1.4061874863075683, intercept_m: 0.019455702721071701, angle_deg: 54.581741758125588, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -1.1998484277524126, intercept_m: 0.018485400531825753, angle_deg: 50.19086944155184, r_min_m: 0.0056249999999999998, r_max_m: 0.013875, n_points: 11, n_inliers: 9, iterations: 46, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -1.5356436952522452, intercept_m: 0.020102040566333239, angle_deg: 56.928117840653655, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -1.1451101888646451, intercept_m: 0.017510349890888139, angle_deg: 48.86998947629035, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 12, n_inliers: 12, iterations: 16, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -1.3516877156183851, intercept_m: 0.018628483731106558, angle_deg: 53.505377042146463, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 14, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -1.3963350496263851, intercept_m: 0.019513811177789248, angle_deg: 54.391257779816705, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 9, iterations: 18, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -1.3285326521476923, intercept_m: 0.018480285266022616, angle_deg: 53.030852591833209, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -1.3252783671983155, intercept_m: 0.018546527441204601, angle_deg: 52.963312346377521, r_min_m: 0.0056249999999999998, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 11, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -1.4604045156677123, intercept_m: 0.019396090845535344, angle_deg: 55.59892737442793, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 12, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -1.4199366919695589, intercept_m: 0.020061756514420447, angle_deg: 54.844619811474196, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 7, iterations: 10, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -1.3159068500305264, intercept_m: 0.018288027520772642, angle_deg: 52.767628136912627, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 9, iterations: 20, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -1.5282440842442166, intercept_m: 0.020635469376296192, angle_deg: 56.80144133577496, r_min_m: 0.0063750000000000005, r_max_m: 0.012375000000000001, n_points: 9, n_inliers: 9, iterations: 29, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -1.2047986436552467, intercept_m: 0.017162632894385264, angle_deg: 50.306844622687244, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 9, iterations: 25, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -1.9094029108542081, intercept_m: 0.023757689694034866, angle_deg: 62.357872972792698, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -1.3320027298461969, intercept_m: 0.01841823369817449, angle_deg: 53.102639148745574, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 11, n_inliers: 10, iterations: 20, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -1.8923562586767144, intercept_m: 0.023696124060962578, angle_deg: 62.146158361861389, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -1.1195741775222015, intercept_m: 0.01712015751902379, angle_deg: 48.228875689557839, r_min_m: 0.004875, r_max_m: 0.013875, n_points: 11, n_inliers: 10, iterations: 15, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -1.8832600108615953, intercept_m: 0.023595784913576612, angle_deg: 62.031960533666172, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -1.3482317333048324, intercept_m: 0.018602039196449632, angle_deg: 53.435219047352568, r_min_m: 0.004875, r_max_m: 0.012375000000000001, n_points: 10, n_inliers: 10, iterations: 14, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -1.8682186765774176, intercept_m: 0.023025861892183017, angle_deg: 61.841226436990944, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -1.425410274143974, intercept_m: 0.019076863144185968, angle_deg: 54.948328015293811, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -1.8467168746043514, intercept_m: 0.022785536490217514, angle_deg: 61.564387498863077, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -1.425410274143974, intercept_m: 0.019076863144185968, angle_deg: 54.948328015293811, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -2.0226111527814763, intercept_m: 0.023908934988670097, angle_deg: 63.691729371361021, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -1.4932270808765047, intercept_m: 0.01931447509571271, angle_deg: 56.190155250133159, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -1.7604672270708346, intercept_m: 0.021968102160061689, angle_deg: 60.402081069662017, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -1.7902264862384103, intercept_m: 0.021092400849022284, angle_deg: 60.812774862749791, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -1.750423009701616, intercept_m: 0.021908183757747335, angle_deg: 60.261083565806629, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -1.9708066399186623, intercept_m: 0.022003655531972952, angle_deg: 63.096468903642297, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 13, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -1.7505917621531775, intercept_m: 0.02190417358227106, angle_deg: 60.263462538841665, r_min_m: 0.0063750000000000005, r_max_m: 0.011625, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -2.020481727677315, intercept_m: 0.022321922420670541, angle_deg: 63.667743626110031, r_min_m: 0.0056249999999999998, r_max_m: 0.010125, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -1.7410352253869783, intercept_m: 0.021751311117826543, angle_deg: 60.128193371580835, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -1.7936589106058189, intercept_m: 0.020645778042415398, angle_deg: 60.859476545348919, r_min_m: 0.004875, r_max_m: 0.010125, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -1.9590224164821071, intercept_m: 0.023204616371443484, angle_deg: 62.957566379236717, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -1.8025965852033623, intercept_m: 0.021109562445616431, angle_deg: 60.980445320473251, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 6, iterations: 14, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -1.683497972380702, intercept_m: 0.021078972837499651, angle_deg: 59.289632743239444, r_min_m: 0.0056249999999999998, r_max_m: 0.010875000000000001, n_points: 8, n_inliers: 5, iterations: 10, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -1.6068738243075373, intercept_m: 0.019302751153983107, angle_deg: 58.10490546259016, r_min_m: 0.004875, r_max_m: 0.010875000000000001, n_points: 9, n_inliers: 8, iterations: 13, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -1.5095331704453354, intercept_m: 0.019590690566263263, angle_deg: 56.477260513699242, r_min_m: 0.0056249999999999998, r_max_m: 0.011625, n_points: 9, n_inliers: 8, iterations: 29, converged: true}
  profile:
    - [0.00037500000000000001, 0.013520609144551797]
    - [0.0011250000000000001, 0.013253054167197843]
    - [0.0018749999999999999, 0.013180247521682927]
    - [0.0026250000000000002, 0.012995569464300616]
    - [0.003375, 0.012786390315232312]
    - [0.0041250000000000002, 0.012583639586711812]
    - [0.004875, 0.012166248903850312]
    - [0.0056249999999999998, 0.011322352235891217]
    - [0.0063750000000000005, 0.010269286971531625]
    - [0.0071250000000000003, 0.0091727643506207615]
    - [0.0078750000000000001, 0.0080340217973079338]
    - [0.0086250000000000007, 0.007166451115029655]
    - [0.0093749999999999997, 0.005567428101456013]
    - [0.010125, 0.0044048463090425767]
    - [0.010875000000000001, 0.00267790741658251]
    - [0.011625, 0.0025668019877212226]
    - [0.012375000000000001, 0.0024245366470497806]
    - [0.013125, 0.0017827318651443488]
    - [0.013875, 0.0021563299000580487]
