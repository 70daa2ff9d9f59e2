test: plate_sinkage
ok: true
shape: circle
b_convention: b = plate radius (Bekker, Wong)
speed_m_s: 0.04
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 9.81
plates:
  - width_m: 0.01
    b_m: 0.005
    area_m2: 7.853981633974484e-05
    centre_m: [0.02, 0]
    initial_surface_m: 0.022576314833194035
    max_inertial_number: 0.003180950158952814
    curve: plate_0.csv
    power_law: {k: 3952241.535156279, n: 0.6164291607570431, r_squared: 0.36722951307770135}
  - width_m: 0.014
    b_m: 0.007
    area_m2: 0.00015393804002589986
    centre_m: [0.02, 0]
    initial_surface_m: 0.022631142108890036
    max_inertial_number: 0.0024684888055984794
    curve: plate_1.csv
    power_law: {k: 16744024.139067283, n: 0.8020372157158617, r_squared: 0.9739793155100548}
bekker:
  k_c: -59336.315483603816  # Pa m^(1-n)
  k_c_std_error: 52855.03610768589
  k_phi: 22082462.029840697  # Pa m^-n
  k_phi_std_error: 18276143.771854036
  n: 0.7687193291970491
  n_std_error: 0.12957627680200215
  r_squared: 0.7482116880354823
  rms_pa: 19727.940975669604
  points: 24
  fit_z_min_m: 0
  fit_z_max_m: 0.003
simulated_time_s: 0.4032391446891294
wall_time_s: 280.347339251
warnings:
  - "plate 1 (0.014 m): only 0.013 m from the bin wall, less than one plate width (the walls carry part of the load)"
  - "Bekker fit: k_c = -59336.3 < 0: the smaller plate gives the higher pressure"
