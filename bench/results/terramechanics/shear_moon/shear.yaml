test: direct_shear
ok: true
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 1.62
shear_speed_m_s: 0.05
area_correction: true
runs:
  - target_normal_stress_pa: 5000
    normal_stress_pa: 5335.374679692656
    peak_shear_stress_pa: 9880.909553530342
    displacement_at_peak_m: 0.002955788198272649
    residual_shear_stress_pa: 7750.924241817564
    servo_error_max: 0.5939610917796309
    inertial_number: 0.003686264904981897
    consolidation_time_s: 0.2705351806982438
    box_side_m: 0.03
    sample_height_m: 0.016288462231240083
    shear_plane_m: 0.008144231115620041
    grains: 445
    grains_above_shear_plane: 216
    janosi_K_m: 0.9999999999999998
    janosi_tau_max_pa: 2394789.013839448
    curve: shear_0.csv
  - target_normal_stress_pa: 10000
    normal_stress_pa: 12060.443568219502
    peak_shear_stress_pa: 12186.754812955622
    displacement_at_peak_m: 0.002760446672385841
    residual_shear_stress_pa: 11646.61301107122
    servo_error_max: 0.2852745535360367
    inertial_number: 0.002451813109518796
    consolidation_time_s: 0.23257333555072274
    box_side_m: 0.03
    sample_height_m: 0.016288462231240083
    shear_plane_m: 0.008144231115620041
    grains: 445
    grains_above_shear_plane: 214
    janosi_K_m: 0.005361674719689173
    janosi_tau_max_pa: 29762.994746260272
    curve: shear_1.csv
  - target_normal_stress_pa: 20000
    normal_stress_pa: 23491.46345958222
    peak_shear_stress_pa: 30193.557389408958
    displacement_at_peak_m: 0.0029557881982438805
    residual_shear_stress_pa: 28296.25442024894
    servo_error_max: 0.23742914372000978
    inertial_number: 0.0017567661986826269
    consolidation_time_s: 0.2460219579751911
    box_side_m: 0.03
    sample_height_m: 0.016288462231240083
    shear_plane_m: 0.008144231115620041
    grains: 445
    grains_above_shear_plane: 212
    janosi_K_m: 0.0023868021658816083
    janosi_tau_max_pa: 40913.94122775676
    curve: shear_2.csv
mohr_coulomb_peak:
  c_pa: 1510.4532663740345
  c_std_error_pa: 5048.626307908694
  phi_deg: 49.41533737681376
  phi_std_error_deg: 7.87130053388418
  r_squared: 0.9282333989637745
  rms_residual_pa: 2432.709897928336
  cohesion_fixed_zero: false
mohr_coulomb_residual:
  c_pa: 4.080273194019135
  c_std_error_pa: 3593.7824230233055
  phi_deg: 49.38666760421162
  phi_std_error_deg: 5.609603350481393
  r_squared: 0.9622271700950014
  rms_residual_pa: 1731.684925421061
  cohesion_fixed_zero: false
mohr_coulomb_peak_cohesionless:
  c_pa: 0
  c_std_error_pa: 0
  phi_deg: 51.39481500103039
  phi_std_error_deg: 2.5749853036918005
  r_squared: 0.9218096211478256
  rms_residual_pa: 2539.2519338681404
  cohesion_fixed_zero: true
janosi:
  K_m: 0.002876878711181638
  K_std_error_m: 0.00037277441883087366
  r_squared: 0.9399604564966172
  up_to_peak: true
simulated_time_s: 0.9291640685635145
wall_time_s: 370.857195336
warnings:
  - "box.side + 2 flange exceeds the bin: the flanges reach past the bin walls (no effect: the grains outside the box are removed)"
  - "normal stress 5000 Pa: the normal-load servo strayed up to 59.4 % while shearing"
  - "normal stress 1e+04 Pa: the normal-load servo strayed up to 28.53 % while shearing"
  - "normal stress 2e+04 Pa: the normal-load servo strayed up to 23.74 % while shearing"
