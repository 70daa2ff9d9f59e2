test: direct_shear
ok: true
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 9.81
shear_speed_m_s: 0.05
area_correction: true
runs:
  - target_normal_stress_pa: 5000
    normal_stress_pa: 6191.972524774749
    peak_shear_stress_pa: 12909.343058713155
    displacement_at_peak_m: 0.002955788198272649
    residual_shear_stress_pa: 12483.087890667144
    servo_error_max: 0.35918695071201473
    inertial_number: 0.003421798983690658
    consolidation_time_s: 0.23151250273860755
    box_side_m: 0.03
    sample_height_m: 0.018261192376150936
    shear_plane_m: 0.009130596188075468
    grains: 501
    grains_above_shear_plane: 244
    janosi_K_m: 0.005397571699289939
    janosi_tau_max_pa: 31995.219062619533
    curve: shear_0.csv
  - target_normal_stress_pa: 10000
    normal_stress_pa: 10430.441653586
    peak_shear_stress_pa: 18139.80984929429
    displacement_at_peak_m: 0.002760446672385841
    residual_shear_stress_pa: 16822.06680317698
    servo_error_max: 0.44571387623235487
    inertial_number: 0.0026364385560611048
    consolidation_time_s: 0.2680028701144848
    box_side_m: 0.03
    sample_height_m: 0.018261192376150936
    shear_plane_m: 0.009130596188075468
    grains: 501
    grains_above_shear_plane: 244
    janosi_K_m: 0.11017460034639391
    janosi_tau_max_pa: 697125.493337692
    curve: shear_1.csv
  - target_normal_stress_pa: 20000
    normal_stress_pa: 23265.488892451038
    peak_shear_stress_pa: 25784.714738083265
    displacement_at_peak_m: 0.0025596869143692303
    residual_shear_stress_pa: 25165.531559530853
    servo_error_max: 0.1827975682340053
    inertial_number: 0.0017652771990768047
    consolidation_time_s: 0.2404554374127832
    box_side_m: 0.03
    sample_height_m: 0.018261192376150936
    shear_plane_m: 0.009130596188075468
    grains: 501
    grains_above_shear_plane: 237
    janosi_K_m: 0.0011656458332537053
    janosi_tau_max_pa: 27116.491772335856
    curve: shear_2.csv
mohr_coulomb_peak:
  c_pa: 9408.256420301073
  c_std_error_pa: 1921.627985656204
  phi_deg: 35.64950818833803
  phi_std_error_deg: 4.7992956662161275
  r_squared: 0.9696677291876754
  rms_residual_pa: 920.803897651323
  cohesion_fixed_zero: false
mohr_coulomb_residual:
  c_pa: 8567.437568424266
  c_std_error_pa: 1124.7102844791616
  phi_deg: 35.80029344112527
  phi_std_error_deg: 2.798367759674804
  r_squared: 0.9895136535885287
  rms_residual_pa: 538.937620292456
  cohesion_fixed_zero: false
mohr_coulomb_peak_cohesionless:
  c_pa: 0
  c_std_error_pa: 0
  phi_deg: 51.615012303822844
  phi_std_error_deg: 4.744898614536516
  r_squared: 0.2425837323554484
  rms_residual_pa: 4601.3153742080285
  cohesion_fixed_zero: true
janosi:
  K_m: 0.0020275778951162815
  K_std_error_m: 0.00021483411916767078
  r_squared: 0.944581836400049
  up_to_peak: true
simulated_time_s: 0.9200044046052325
wall_time_s: 341.005353308
warnings:
  - "box.side + 2 flange exceeds the bin: the flanges reach past the bin walls (no effect: the grains outside the box are removed)"
  - "normal stress 5000 Pa: the normal-load servo strayed up to 35.92 % while shearing"
  - "normal stress 1e+04 Pa: the normal-load servo strayed up to 44.57 % while shearing"
