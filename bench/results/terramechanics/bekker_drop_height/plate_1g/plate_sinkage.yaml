test: plate_sinkage
ok: true
shape: circle
b_convention: b = plate radius (Bekker, Wong)
speed_m_s: 0.02
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 9.81
plates:
  - width_m: 0.03
    b_m: 0.015
    area_m2: 0.0007068583470577034
    centre_m: [0.07, 0]
    initial_surface_m: 0.059145841881549255
    max_inertial_number: 0.0008207400924214206
    curve: plate_0.csv
    power_law: {k: 308934.2747808728, n: 0.25749034933566045, r_squared: 0.8327876182898479}
  - width_m: 0.042
    b_m: 0.021
    area_m2: 0.001385442360233099
    centre_m: [0.07, 0]
    initial_surface_m: 0.05895662080953912
    max_inertial_number: 0.0005608540141480497
    curve: plate_1.csv
    power_law: {k: 318058.49257871485, n: 0.25248393695065696, r_squared: 0.9746907988030693}
bekker:
  k_c: -878.0275400124525  # Pa m^(1-n)
  k_c_std_error: 192.86493091496914
  k_phi: 363402.26507040946  # Pa m^-n
  k_phi_std_error: 19015.46502021424
  n: 0.25475859437210313
  n_std_error: 0.00879237269549372
  r_squared: 0.9049010926050057
  rms_pa: 5462.508473775505
  points: 120
  fit_z_min_m: 0
  fit_z_max_m: 0
simulated_time_s: 0.9464715131334229
wall_time_s: 1075.182835823
warnings:
  - "Bekker fit: k_c = -878.028 < 0: the smaller plate gives the higher pressure"
