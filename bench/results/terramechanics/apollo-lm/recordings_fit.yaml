set: data/recordings/apollo-lm/manifest.yaml
material: "RS soil: red crushed volcanic scoria, narrowly graded (Bendix LM Soil Mechanics Study soils No. 1, 3 and 4; properties in README.md)"
plate_sinkage:
  - id: lpt095-loose-4in
    b_m: 0.0508
    start_depth_m: 0
    power_law_k: 906760.4719121832
    power_law_n: 1.0082104174791149
    r_squared: 0.9943317354103927
  - id: lpt052-loose-2in-start1in
    b_m: 0.0254
    start_depth_m: 0.0254
    power_law_k: 539366.6943557758
    power_law_n: 0.9190502975443628
    r_squared: 0.9750385923332712
  - id: lpt053-loose-2in-start2in
    b_m: 0.0254
    start_depth_m: 0.0508
    power_law_k: 740764.5571821191
    power_law_n: 1.095394105360091
    r_squared: 0.9191140585480785
  - id: lpt024-dense-4in-1ipm
    b_m: 0.0508
    start_depth_m: 0
    power_law_k: 12862615.590833336
    power_law_n: 0.803000123579771
    r_squared: 0.9502523861365668
  - id: lpt025-dense-4in-2ipm
    b_m: 0.0508
    start_depth_m: 0
    power_law_k: 1859767.8945440028
    power_law_n: 0.34744822236776346
    r_squared: 0.9552550232430299
  - id: lpt073-dense-4in-bin18x36
    b_m: 0.0508
    start_depth_m: 0
    power_law_k: 8184700.975518427
    power_law_n: 0.6401001337856946
    r_squared: 0.9263118997738521
  - id: lpt064a-dense-4in-bin54x36
    b_m: 0.0508
    start_depth_m: 0
    power_law_k: 8958504.787104197
    power_law_n: 0.6276610622222811
    r_squared: 0.9872452497698093
bekker:
  - bed_state: relative_density 0
    curves: [lpt095-loose-4in, lpt052-loose-2in-start1in, lpt053-loose-2in-start2in]
    k_c: -13686.181421827543
    k_c_std_error: 858.7287111345155
    k_phi: 1165824.8677994015
    k_phi_std_error: 56327.30386413942
    n: 1.0026284137244867
    n_std_error: 0.02194329518086793
    r_squared: 0.9780246832836803
    rms_pa: 5779.478598285714
    warnings: ["k_c = -13686.2 < 0: the smaller plate gives the higher pressure"]
mohr_coulomb_all_peaks: {c_pa: 21881.98339945743, c_std_error_pa: 3862.3766062197483, phi_deg: 45.892896525067435, phi_std_error_deg: 1.0570250625742146, rms_residual_pa: 4540.143621187331, tests: 7}
mohr_coulomb_all_peaks_cohesionless: {c_pa: 0, c_std_error_pa: 0, phi_deg: 50.54886532835629, phi_std_error_deg: 1.151621491634178, rms_residual_pa: 12366.700704489125, tests: 7}
mohr_coulomb_curve_peaks: {c_pa: 18928.395427806114, c_std_error_pa: 6135.492953184436, phi_deg: 45.89112714140059, phi_std_error_deg: 2.0483998676107733, rms_residual_pa: 4176.504272696732, tests: 3}
mohr_coulomb_curve_ends: {c_pa: 7942.8519771781375, c_std_error_pa: 3068.423711576366, phi_deg: 47.12481952558129, phi_std_error_deg: 0.9789606452366353, rms_residual_pa: 2088.713138394411, tests: 3}
janosi_shared: {K_m: 0.0008008255762111748, K_std_error_m: 0, r_squared: 0.9481084031352969, up_to_peak: true}
