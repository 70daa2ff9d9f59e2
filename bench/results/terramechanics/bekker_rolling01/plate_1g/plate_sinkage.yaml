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
    initial_surface_m: 0.058996806872690766
    max_inertial_number: 0.0023113717626012105
    curve: plate_0.csv
    power_law: {k: 170059.0540536854, n: 0.5096561808552433, r_squared: 0.7561595180824745}
  - width_m: 0.042
    b_m: 0.021
    area_m2: 0.001385442360233099
    centre_m: [0.07, 0]
    initial_surface_m: 0.059044735249509095
    max_inertial_number: 0.0015541427417398973
    curve: plate_1.csv
    power_law: {k: 72723.92609362844, n: 0.3201203020451431, r_squared: 0.711292527039169}
bekker:
  k_c: -268.13235106683004  # Pa m^(1-n)
  k_c_std_error: 170.54829887228124
  k_phi: 120887.29982185297  # Pa m^-n
  k_phi_std_error: 18310.90694069782
  n: 0.40351540227861366
  n_std_error: 0.027171015016595905
  r_squared: 0.7209230744188782
  rms_pa: 2380.0158714805343
  points: 122
  fit_z_min_m: 0
  fit_z_max_m: 0
simulated_time_s: 0.9516687748786846
wall_time_s: 1945.349765483
warnings:
  - "Bekker fit: k_c = -268.132 < 0: the smaller plate gives the higher pressure"
