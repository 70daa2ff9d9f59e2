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
    initial_surface_m: 0.05886654204370151
    max_inertial_number: 0.0008671063909536924
    curve: plate_0.csv
    power_law: {k: 263821.45117145753, n: 0.23436605331830412, r_squared: 0.8932028201251971}
  - width_m: 0.042
    b_m: 0.021
    area_m2: 0.001385442360233099
    centre_m: [0.07, 0]
    initial_surface_m: 0.05892498240720455
    max_inertial_number: 0.0005801912648755021
    curve: plate_1.csv
    power_law: {k: 241659.3103772064, n: 0.2203898152263613, r_squared: 0.9189181455775574}
bekker:
  k_c: 259.2538657050444  # Pa m^(1-n)
  k_c_std_error: 142.81354498566284
  k_phi: 237812.45545085333  # Pa m^-n
  k_phi_std_error: 12312.837084164463
  n: 0.22746321439787087
  n_std_error: 0.0078072101083652146
  r_squared: 0.9044012487853457
  rms_pa: 4712.563694299395
  points: 121
  fit_z_min_m: 0
  fit_z_max_m: 0
simulated_time_s: 0.9611173055573556
wall_time_s: 1008.055586996
warnings:
  []
