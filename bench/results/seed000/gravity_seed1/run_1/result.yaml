ok: true
error: ""
angle_deg: 23.624913377200599
angle_std_deg: 6.2302840054991711
particles: 5018
simulated_time: 0.47200229632380303
wall_time: 206.43978119100001
steps: 317420
warnings:
  - "measurement: pile height 0.005605 m = 5.6 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.87 d50 + bottom 1.87 d50"
  - "measurement: 63 of 72 sides skipped: fewer than 5 surface bins in the fit band"
  - "measurement: 1 side fits reached opt.max_iterations = 50 without converging"
  - "measurement: averaged profile has too few points in the fit band; profile_angle_deg is NaN"
metrics:
  angle_of_repose_deg: 23.624913377200599
  angle_of_repose_std_deg: 6.2302840054991711
  clumps_fjs1_elongated: 242
  clumps_fjs1_flat: 252
  clumps_fjs1_general: 249
  clumps_fjs1_sphere_like: 257
  crop_bottom_m: 0.0018682992288251458
  crop_reduced: 1
  crop_top_m: 0.0018682992288251458
  discharge_end_time_s: 0.26200127465265349
  funnel_outlet_height_m: 0.0084108518764222286
  kinetic_energy_per_particle_j: 9.0148613135148094e-12
  particles_in_funnel: 0
  particles_in_pile: 5018
  particles_lost: 0
  pile_height_m: 0.0056048976864754366
  pile_radius_m: 0.013222454057752122
  profile_angle_deg: .nan
  settle_end_time_s: 0.13200064219176347
  sides_fitted: 9
  simulated_time_s: 0.47200229632380303
  steps: 317420
  terminated_on_ke: 1
  time_step_s: 1.4869960819156985e-06
  wall_time_s: 206.43978119100001
measurement:
  mean_deg: 23.624913377200599
  std_deg: 6.2302840054991711
  profile_angle_deg: .nan
  d50_m: 0.001
  apex_z_m: 0.0056048976864754366
  pile_height_m: 0.0056048976864754366
  crop_top_m: 0.0018682992288251458
  crop_bottom_m: 0.0018682992288251458
  fit_z_min_m: 0.0018682992288251458
  fit_z_max_m: 0.0037365984576502908
  crop_reduced: true
  n_particles: 5018
  n_particles_above_plate: 5018
  n_sections: 36
  n_sides_total: 72
  n_sides_fitted: 9
  n_sides_skipped: 63
  representative_section: 25
  representative_azimuth_rad: 2.1816615649929121
  side_angles_deg: [20.263805822057456, 22.668322944338289, 19.872767588895353, 22.915959855597613, 13.935419170598808, 25.079344605650547, 35.11972103446346, 30.877542500213647, 21.891336872990205]
  warnings:
    - pile height 0.005605 m = 5.6 d50 is too small for the requested crop (top 2 d50 + bottom 2 d50); crop reduced to top 1.87 d50 + bottom 1.87 d50
    - "63 of 72 sides skipped: fewer than 5 surface bins in the fit band"
    - 1 side fits reached opt.max_iterations = 50 without converging
    - averaged profile has too few points in the fit band; profile_angle_deg is NaN
  sides:
    - {section: 6, side: -1, azimuth_rad: 3.6651914291880918, slope: -0.3691932531384251, intercept_m: 0.0064599555717734115, angle_deg: 20.263805822057456, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 4, iterations: 14, converged: true}
    - {section: 17, side: 1, azimuth_rad: 1.4835298641951802, slope: -0.41765960026632665, intercept_m: 0.0066259719107362378, angle_deg: 22.668322944338289, r_min_m: 0.0054999999999999997, r_max_m: 0.0115, n_points: 7, n_inliers: 7, iterations: 12, converged: true}
    - {section: 24, side: -1, azimuth_rad: 5.2359877559829879, slope: -0.36145746082937885, intercept_m: 0.006314629249573365, angle_deg: 19.872767588895353, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 12, converged: true}
    - {section: 25, side: -1, azimuth_rad: 5.3232542185827052, slope: -0.42274483258826062, intercept_m: 0.0067720429864755894, angle_deg: 22.915959855597613, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 26, side: -1, azimuth_rad: 5.4105206811824216, slope: -0.24813112204300686, intercept_m: 0.0049124905869528807, angle_deg: 13.935419170598808, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 16, converged: true}
    - {section: 27, side: -1, azimuth_rad: 5.497787143782138, slope: -0.46799469344165234, intercept_m: 0.0069735602771108032, angle_deg: 25.079344605650547, r_min_m: 0.0045000000000000005, r_max_m: 0.0115, n_points: 8, n_inliers: 8, iterations: 9, converged: true}
    - {section: 32, side: 1, azimuth_rad: 2.7925268031909272, slope: -0.70332610683216401, intercept_m: 0.0092628755532389237, angle_deg: 35.11972103446346, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 5, iterations: 11, converged: true}
    - {section: 33, side: 1, azimuth_rad: 2.879793265790644, slope: -0.59795542690572057, intercept_m: 0.0084322782940821975, angle_deg: 30.877542500213647, r_min_m: 0.0074999999999999997, r_max_m: 0.0115, n_points: 5, n_inliers: 4, iterations: 50, converged: false}
    - {section: 34, side: 1, azimuth_rad: 2.9670597283903604, slope: -0.40182179886448416, intercept_m: 0.0064338128234532064, angle_deg: 21.891336872990205, r_min_m: 0.0065000000000000006, r_max_m: 0.010500000000000001, n_points: 5, n_inliers: 5, iterations: 9, converged: true}
  profile:
    - [0.00050000000000000001, 0.0051607638659205909]
    - [0.0015, 0.0048275170578257719]
    - [0.0025000000000000001, 0.0050541318152787533]
    - [0.0035000000000000001, 0.0049978196194375305]
    - [0.0045000000000000005, 0.0048406281569244496]
    - [0.0054999999999999997, 0.004693950586902338]
    - [0.0065000000000000006, 0.0042994768336341504]
    - [0.0074999999999999997, 0.003724480365156766]
    - [0.0085000000000000006, 0.0031937366964488985]
    - [0.0094999999999999998, 0.0027731615633361214]
    - [0.010500000000000001, 0.0022112167824922331]
    - [0.0115, 0.0014662731808957287]
    - [0.012500000000000001, 0.00101795662349397]
    - [0.0135, 0.00089460571627019857]
    - [0.014500000000000001, 0.00095213612166571702]
