ok: true
error: ""
angle_deg: 37.160200179007866
angle_std_deg: 2.1553393565838985
particles: 13204
simulated_time: 4.0000041185352817
wall_time: 2983.134184518
steps: 584924
warnings:
  - funnel cylinder extended from 0.02 m to 0.04176 m to hold 19514 particles
  - max_time 4 s reached in phase 'discharge' before the kinetic-energy criterion (KE per particle 3.51893e-09 J, threshold 1e-09 J); the pile is measured as it is
  - "measurement: pile height 0.02833 m = 18.9 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.29 d50 + bottom 6.29 d50"
metrics:
  angle_of_repose_deg: 37.160200179007866
  angle_of_repose_std_deg: 2.1553393565838985
  crop_bottom_m: 0.0094424822759790732
  crop_reduced: 1
  crop_top_m: 0.0094424822759790732
  funnel_outlet_height_m: 0.040000000000000001
  kinetic_energy_per_particle_j: 3.5189327398846875e-09
  particles_in_flight: 279
  particles_in_funnel: 6017
  particles_in_pile: 13204
  particles_lost: 14
  pile_height_m: 0.028327446827937218
  pile_mass_kg: 0.067666842705502814
  pile_radius_m: 0.030647600784464841
  profile_angle_deg: 36.827741813483073
  settle_end_time_s: 0.053914752122237598
  sides_fitted: 72
  simulated_time_s: 4.0000041185352817
  steps: 584924
  terminated_on_ke: 0
  time_step_s: 6.8385022986107611e-06
  wall_time_s: 2983.134184518
measurement:
  mean_deg: 37.160200179007866
  std_deg: 2.1553393565838985
  profile_angle_deg: 36.827741813483073
  d50_m: 0.0015
  apex_z_m: 0.028327446827937218
  pile_height_m: 0.028327446827937218
  crop_top_m: 0.0094424822759790732
  crop_bottom_m: 0.0094424822759790732
  fit_z_min_m: 0.0094424822759790732
  fit_z_max_m: 0.018884964551958143
  crop_reduced: true
  n_particles: 13204
  n_particles_above_plate: 13204
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 72
  n_sides_skipped: 0
  representative_section: 15
  representative_azimuth_rad: 1.308996938995747
  side_angles_deg: [38.634622348908422, 40.836692896855254, 34.150820484205461, 40.851889828446069, 35.585346979566559, 38.194024378199934, 37.496565950280626, 38.233901786894748, 37.923975141935607, 40.449625294670795, 38.115561199893392, 44.620620406485855, 36.143144319701072, 40.596356080058847, 34.803711805300381, 36.793499127387854, 35.460778265667351, 37.436716402268218, 34.110803339551751, 37.688052297501152, 34.97280635964362, 35.89994348110951, 35.767755805283933, 39.544753866461022, 34.969971792991771, 35.030324870372077, 36.129211000048748, 36.038427376653793, 39.302736708035873, 34.446103431097569, 36.660964982270343, 37.161560118843887, 36.745916946829716, 35.754295010684039, 37.125112863659893, 34.320987995326341, 37.492220053646228, 34.92001970359469, 39.757116782884005, 35.157195607103802, 39.851050813872675, 36.433940802052412, 35.296747017524893, 35.101093858922098, 34.763851529940439, 34.148210960469328, 37.511735263940722, 34.966089732393215, 39.929353061131337, 37.44220874195392, 38.059165526205184, 38.934724638825131, 40.332216136643204, 38.931974529155802, 39.707988877766503, 40.619317270542474, 36.964208480874312, 37.995424464395228, 37.740508375025364, 37.487812234689095, 38.900083963176201, 37.997995060337416, 38.074968934376344, 39.084622829840512, 36.33351832441533, 36.896923242945753, 33.46557480183003, 34.588345187593077, 34.765066557676967, 34.338235396032857, 36.235581470538243, 37.311741713160494]
  warnings:
    - pile height 0.02833 m = 18.9 d50 is too small for the requested crop (top 10 d50 + bottom 10 d50); crop reduced to top 6.29 d50 + bottom 6.29 d50
  sides:
    - {section: 0, side: 1, azimuth_rad: 0, slope: -0.79927934714785631, intercept_m: 0.030775609511914329, angle_deg: 38.634622348908422, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 0, side: -1, azimuth_rad: 3.1415926535897931, slope: -0.86429502976036132, intercept_m: 0.031760778213270002, angle_deg: 40.836692896855254, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 15, converged: true}
    - {section: 1, side: 1, azimuth_rad: 0.087266462599716474, slope: -0.67834525409882407, intercept_m: 0.028202065694458794, angle_deg: 34.150820484205461, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 1, side: -1, azimuth_rad: 3.2288591161895095, slope: -0.86475850573647606, intercept_m: 0.031811464502696847, angle_deg: 40.851889828446069, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 6, converged: true}
    - {section: 2, side: 1, azimuth_rad: 0.17453292519943295, slope: -0.71554292775399042, intercept_m: 0.028963682366543807, angle_deg: 35.585346979566559, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 2, side: -1, azimuth_rad: 3.3161255787892259, slope: -0.78675353939965409, intercept_m: 0.030278094535301309, angle_deg: 38.194024378199934, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 8, converged: true}
    - {section: 3, side: 1, azimuth_rad: 0.26179938779914941, slope: -0.76723176743352428, intercept_m: 0.030142478993219288, angle_deg: 37.496565950280626, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 3, side: -1, azimuth_rad: 3.4033920413889427, slope: -0.78788095496898236, intercept_m: 0.030170778623603921, angle_deg: 38.233901786894748, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 4, side: 1, azimuth_rad: 0.3490658503988659, slope: -0.77915101442728385, intercept_m: 0.030411687246699317, angle_deg: 37.923975141935607, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 16, converged: true}
    - {section: 4, side: -1, azimuth_rad: 3.4906585039886591, slope: -0.85256128248635477, intercept_m: 0.031286312152723456, angle_deg: 40.449625294670795, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 9, converged: true}
    - {section: 5, side: 1, azimuth_rad: 0.43633231299858238, slope: -0.78453882535439534, intercept_m: 0.030284938581476628, angle_deg: 38.115561199893392, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 13, converged: true}
    - {section: 5, side: -1, azimuth_rad: 3.5779249665883754, slope: -0.98684407265009277, intercept_m: 0.033999135209171694, angle_deg: 44.620620406485855, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 5, iterations: 48, converged: true}
    - {section: 6, side: 1, azimuth_rad: 0.52359877559829882, slope: -0.73036660060295078, intercept_m: 0.028905271112374561, angle_deg: 36.143144319701072, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 12, converged: true}
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.85699334760503643, intercept_m: 0.03135579346008488, angle_deg: 40.596356080058847, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 8, converged: true}
    - {section: 7, side: 1, azimuth_rad: 0.6108652381980153, slope: -0.69511418662068858, intercept_m: 0.028389119884639318, angle_deg: 34.803711805300381, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 7, side: -1, azimuth_rad: 3.7524578917878086, slope: -0.74791863385383395, intercept_m: 0.02939985186398715, angle_deg: 36.793499127387854, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 31, converged: true}
    - {section: 8, side: 1, azimuth_rad: 0.69813170079773179, slope: -0.71226073407648882, intercept_m: 0.028670064371838333, angle_deg: 35.460778265667351, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 8, side: -1, azimuth_rad: 3.839724354387525, slope: -0.765573642574081, intercept_m: 0.029593586995556705, angle_deg: 37.436716402268218, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 23, converged: true}
    - {section: 9, side: 1, azimuth_rad: 0.78539816339744828, slope: -0.67732592135019376, intercept_m: 0.028101290239741245, angle_deg: 34.110803339551751, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 7, converged: true}
    - {section: 9, side: -1, azimuth_rad: 3.9269908169872414, slope: -0.77255479324617304, intercept_m: 0.029562561304078073, angle_deg: 37.688052297501152, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 10, side: 1, azimuth_rad: 0.87266462599716477, slope: -0.69950045356645352, intercept_m: 0.028567793404410034, angle_deg: 34.97280635964362, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 8, converged: true}
    - {section: 10, side: -1, azimuth_rad: 4.0142572795869578, slope: -0.72387777330619663, intercept_m: 0.029196043548860379, angle_deg: 35.89994348110951, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 17, converged: true}
    - {section: 11, side: 1, azimuth_rad: 0.95993108859688114, slope: -0.72036759563741359, intercept_m: 0.028934435574892826, angle_deg: 35.767755805283933, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 19, converged: true}
    - {section: 11, side: -1, azimuth_rad: 4.1015237421866741, slope: -0.82564911649671491, intercept_m: 0.031278009102974735, angle_deg: 39.544753866461022, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 12, side: 1, azimuth_rad: 1.0471975511965976, slope: -0.69942677664686126, intercept_m: 0.028564795727864172, angle_deg: 34.969971792991771, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 12, side: -1, azimuth_rad: 4.1887902047863905, slope: -0.70099659507152678, intercept_m: 0.028532771457165308, angle_deg: 35.030324870372077, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 13, side: 1, azimuth_rad: 1.1344640137963142, slope: -0.7299937624701045, intercept_m: 0.029023532576071785, angle_deg: 36.129211000048748, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 19, converged: true}
    - {section: 13, side: -1, azimuth_rad: 4.2760566673861078, slope: -0.72756774207030039, intercept_m: 0.028845528015941382, angle_deg: 36.038427376653793, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 17, converged: true}
    - {section: 14, side: 1, azimuth_rad: 1.2217304763960306, slope: -0.81857028253012598, intercept_m: 0.031044433737561345, angle_deg: 39.302736708035873, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 14, side: -1, azimuth_rad: 4.3633231299858242, slope: -0.68589684893912473, intercept_m: 0.027675974007936626, angle_deg: 34.446103431097569, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 15, side: 1, azimuth_rad: 1.308996938995747, slope: -0.74431776077326406, intercept_m: 0.029342178874601839, angle_deg: 36.660964982270343, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 15, side: -1, azimuth_rad: 4.4505895925855405, slope: -0.75798441236916947, intercept_m: 0.029265823706924175, angle_deg: 37.161560118843887, r_min_m: 0.014250000000000001, r_max_m: 0.024750000000000001, n_points: 8, n_inliers: 8, iterations: 14, converged: true}
    - {section: 16, side: 1, azimuth_rad: 1.3962634015954636, slope: -0.74662442389292605, intercept_m: 0.029142056431116514, angle_deg: 36.745916946829716, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 18, converged: true}
    - {section: 16, side: -1, azimuth_rad: 4.5378560551852569, slope: -0.72001080603604029, intercept_m: 0.028509224659373819, angle_deg: 35.754295010684039, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 18, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.75698329107478091, intercept_m: 0.029623888211568739, angle_deg: 37.125112863659893, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 12, converged: true}
    - {section: 17, side: -1, azimuth_rad: 4.6251225177849733, slope: -0.68269064940060697, intercept_m: 0.02779019728055708, angle_deg: 34.320987995326341, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 18, side: 1, azimuth_rad: 1.5707963267948966, slope: -0.76711127542749458, intercept_m: 0.030128871651873987, angle_deg: 37.492220053646228, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 18, side: -1, azimuth_rad: 4.7123889803846897, slope: -0.69812924253750541, intercept_m: 0.028273178962238514, angle_deg: 34.92001970359469, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 6, iterations: 12, converged: true}
    - {section: 19, side: 1, azimuth_rad: 1.6580627893946129, slope: -0.83190137211349813, intercept_m: 0.031319265470164941, angle_deg: 39.757116782884005, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 12, converged: true}
    - {section: 19, side: -1, azimuth_rad: 4.7996554429844061, slope: -0.70430415123005141, intercept_m: 0.028398846869706926, angle_deg: 35.157195607103802, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 6, iterations: 9, converged: true}
    - {section: 20, side: 1, azimuth_rad: 1.7453292519943295, slope: -0.83467922455654209, intercept_m: 0.031487663949492165, angle_deg: 39.851050813872675, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 19, converged: true}
    - {section: 20, side: -1, azimuth_rad: 4.8869219055841224, slope: -0.73817835536169629, intercept_m: 0.028893352153227941, angle_deg: 36.433940802052412, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 6, iterations: 16, converged: true}
    - {section: 21, side: 1, azimuth_rad: 1.8325957145940461, slope: -0.70795423273530711, intercept_m: 0.029365783631078987, angle_deg: 35.296747017524893, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 8, iterations: 34, converged: true}
    - {section: 21, side: -1, azimuth_rad: 4.9741883681838388, slope: -0.70284029317227992, intercept_m: 0.028196160219143954, angle_deg: 35.101093858922098, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 22, side: 1, azimuth_rad: 1.9198621771937623, slope: -0.69408284458870229, intercept_m: 0.029038114604109547, angle_deg: 34.763851529940439, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 8, iterations: 26, converged: true}
    - {section: 22, side: -1, azimuth_rad: 5.0614548307835552, slope: -0.6782787538371664, intercept_m: 0.027729774376117226, angle_deg: 34.148210960469328, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 23, side: 1, azimuth_rad: 2.0071286397934789, slope: -0.76765245364946266, intercept_m: 0.030391347885840414, angle_deg: 37.511735263940722, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 6, converged: true}
    - {section: 23, side: -1, azimuth_rad: 5.1487212933832716, slope: -0.69932588121844574, intercept_m: 0.028100854692742525, angle_deg: 34.966089732393215, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 10, converged: true}
    - {section: 24, side: 1, azimuth_rad: 2.0943951023931953, slope: -0.8370006241043888, intercept_m: 0.031503381481058405, angle_deg: 39.929353061131337, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 11, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.76572569663322465, intercept_m: 0.029818055636113703, angle_deg: 37.44220874195392, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 26, converged: true}
    - {section: 25, side: 1, azimuth_rad: 2.1816615649929121, slope: -0.78294992985675771, intercept_m: 0.029850580458628449, angle_deg: 38.059165526205184, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 6, iterations: 11, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.80789942458589847, intercept_m: 0.031135824870257862, angle_deg: 38.934724638825131, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 10, converged: true}
    - {section: 26, side: 1, azimuth_rad: 2.2689280275926285, slope: -0.84902880670819036, intercept_m: 0.031481968041103668, angle_deg: 40.332216136643204, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 9, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.80782010052188724, intercept_m: 0.031352688389808259, angle_deg: 38.931974529155802, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 6, iterations: 19, converged: true}
    - {section: 27, side: 1, azimuth_rad: 2.3561944901923448, slope: -0.83045155982838659, intercept_m: 0.031149599969012894, angle_deg: 39.707988877766503, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 17, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.85768865948660211, intercept_m: 0.032268416849113309, angle_deg: 40.619317270542474, r_min_m: 0.01575, r_max_m: 0.02775, n_points: 9, n_inliers: 9, iterations: 25, converged: true}
    - {section: 28, side: 1, azimuth_rad: 2.4434609527920612, slope: -0.75257511041565961, intercept_m: 0.029650087924546625, angle_deg: 36.964208480874312, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 28, side: -1, azimuth_rad: 5.5850536063818543, slope: -0.78115703036939832, intercept_m: 0.030467017818152104, angle_deg: 37.995424464395228, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 29, side: 1, azimuth_rad: 2.530727415391778, slope: -0.77401778620481398, intercept_m: 0.029887211427854617, angle_deg: 37.740508375025364, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 16, converged: true}
    - {section: 29, side: -1, azimuth_rad: 5.6723200689815716, slope: -0.7669890809183002, intercept_m: 0.030139709742185009, angle_deg: 37.487812234689095, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 23, converged: true}
    - {section: 30, side: 1, azimuth_rad: 2.617993877991494, slope: -0.8069006991497748, intercept_m: 0.030707882097028145, angle_deg: 38.900083963176201, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 14, converged: true}
    - {section: 30, side: -1, azimuth_rad: 5.7595865315812871, slope: -0.78122927539172504, intercept_m: 0.029989223493893425, angle_deg: 37.997995060337416, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 31, side: 1, azimuth_rad: 2.7052603405912108, slope: -0.78339492897782803, intercept_m: 0.030265953669866501, angle_deg: 38.074968934376344, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 7, iterations: 18, converged: true}
    - {section: 31, side: -1, azimuth_rad: 5.8468529941810043, slope: -0.81223241853078665, intercept_m: 0.030636250879778889, angle_deg: 39.084622829840512, r_min_m: 0.01575, r_max_m: 0.024750000000000001, n_points: 7, n_inliers: 7, iterations: 10, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.73547408795041314, intercept_m: 0.029204713714001799, angle_deg: 36.33351832441533, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 13, converged: true}
    - {section: 32, side: -1, azimuth_rad: 5.9341194567807207, slope: -0.75073726970518162, intercept_m: 0.029533332298239266, angle_deg: 36.896923242945753, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 16, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.66102185106838185, intercept_m: 0.027542507425695053, angle_deg: 33.46557480183003, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 26, converged: true}
    - {section: 33, side: -1, azimuth_rad: 6.0213859193804371, slope: -0.68955361435855911, intercept_m: 0.028374742784031255, angle_deg: 34.588345187593077, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 9, iterations: 6, converged: true}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.69411426741029769, intercept_m: 0.02818220271151094, angle_deg: 34.765066557676967, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 19, converged: true}
    - {section: 34, side: -1, azimuth_rad: 6.1086523819801535, slope: -0.68313206123276438, intercept_m: 0.028385324434963093, angle_deg: 34.338235396032857, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 7, iterations: 28, converged: true}
    - {section: 35, side: 1, azimuth_rad: 3.0543261909900767, slope: -0.73284346262403932, intercept_m: 0.028837573196176997, angle_deg: 36.235581470538243, r_min_m: 0.014250000000000001, r_max_m: 0.026249999999999999, n_points: 9, n_inliers: 8, iterations: 15, converged: true}
    - {section: 35, side: -1, azimuth_rad: 6.1959188445798699, slope: -0.76211976538846538, intercept_m: 0.029918381960023402, angle_deg: 37.311741713160494, r_min_m: 0.01575, r_max_m: 0.026249999999999999, n_points: 8, n_inliers: 8, iterations: 13, converged: true}
  profile:
    - [0.00075000000000000002, 0.024039540964228747]
    - [0.0022500000000000003, 0.024461406390955207]
    - [0.0037499999999999999, 0.023962383927301059]
    - [0.0052500000000000003, 0.024078382196835373]
    - [0.0067499999999999999, 0.023814741986534011]
    - [0.0082500000000000004, 0.022942524345185285]
    - [0.00975, 0.022125886181340891]
    - [0.01125, 0.020971257199451046]
    - [0.012750000000000001, 0.019844600774253998]
    - [0.014250000000000001, 0.018641450562487914]
    - [0.01575, 0.017625335900162839]
    - [0.017250000000000001, 0.016633160302468735]
    - [0.018749999999999999, 0.015552477909607596]
    - [0.020250000000000001, 0.014387703779321741]
    - [0.021750000000000002, 0.01337440836472107]
    - [0.02325, 0.012143280996364962]
    - [0.024750000000000001, 0.01083398476145473]
    - [0.026249999999999999, 0.0096835963432372798]
    - [0.02775, 0.0083441535995399992]
    - [0.029250000000000002, 0.0070583408967692897]
    - [0.03075, 0.0051780606660461999]
    - [0.032250000000000001, 0.0029230099715523397]
