test: plate_sinkage
ok: true
shape: circle
b_convention: b = plate radius (Bekker, Wong)
speed_m_s: 0.04
d50_m: 0.003
grain_density_kg_m3: 2900
gravity_m_s2: 1.62
plates:
  - width_m: 0.01
    b_m: 0.005
    area_m2: 7.853981633974484e-05
    centre_m: [0.02, 0]
    initial_surface_m: 0.019401051258226328
    max_inertial_number: 0.005838098500085874
    curve: plate_0.csv
    power_law: {k: 115459632172412.14, n: 3.782508027098766, r_squared: 0.7786828070769372}
  - width_m: 0.014
    b_m: 0.007
    area_m2: 0.00015393804002589986
    centre_m: [0.02, 0]
    initial_surface_m: 0.01909853045131457
    max_inertial_number: 0.008751566516370015
    curve: plate_1.csv
    power_law: {k: 13170012.329905132, n: 0.9223726996338064, r_squared: 0.9115397446206692}
bekker:
  k_c: -232869.17524832027  # Pa m^(1-n)
  k_c_std_error: 193962.9070469244
  k_phi: 51769409.38484523  # Pa m^-n
  k_phi_std_error: 43010919.79105407
  n: 0.9775616225453978
  n_std_error: 0.1343956838239598
  r_squared: 0.9066197536697369
  rms_pa: 5551.458083402076
  points: 24
  fit_z_min_m: 0
  fit_z_max_m: 0.003
simulated_time_s: 0.4386940014922504
wall_time_s: 284.975447425
warnings:
  - "plate 1 (0.014 m): only 0.013 m from the bin wall, less than one plate width (the walls carry part of the load)"
  - "Bekker fit: k_c = -232869 < 0: the smaller plate gives the higher pressure"
