test: plate_sinkage
ok: true
shape: circle
b_convention: b = plate radius (Bekker, Wong)
speed_m_s: 0.02
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 9.81
plates:
  - width_m: 0.04
    b_m: 0.02
    area_m2: 0.0012566370614359175
    centre_m: [0.1, 0]
    initial_surface_m: 0.07902344172709147
    max_inertial_number: 0.0006219382715898503
    curve: plate_0.csv
    power_law: {k: 177439.28720456408, n: 0.16998665890949194, r_squared: 0.8781709510706537}
  - width_m: 0.055
    b_m: 0.0275
    area_m2: 0.002375829444277281
    centre_m: [0.1, 0]
    initial_surface_m: 0.0790543569365051
    max_inertial_number: 0.00044230786853997265
    curve: plate_1.csv
    power_law: {k: 166977.57754168514, n: 0.15595609215105566, r_squared: 0.9425166145297761}
bekker:
  k_c: -77.20117359491515  # Pa m^(1-n)
  k_c_std_error: 99.90317622754525
  k_phi: 175275.8917921436  # Pa m^-n
  k_phi_std_error: 6107.133584706725
  n: 0.16273953022851428
  n_std_error: 0.005109168093463034
  r_squared: 0.9065547683367738
  rms_pa: 3674.169213545859
  points: 146
  fit_z_min_m: 0
  fit_z_max_m: 0
simulated_time_s: 1.1052387414949645
wall_time_s: 2451.198254111
warnings:
  - "Bekker fit: k_c = -77.2012 < 0: the smaller plate gives the higher pressure"
