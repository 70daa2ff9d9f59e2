recording_set: data/recordings/qhe-triaxial/manifest.yaml
baseline_material: test/data/mismatch/qhe_friction_only.yaml
verdict: boundary_friction
winner: boundary_friction
strength: 0.59999999999999998
sentence: "Baseline (test/data/mismatch/qhe_friction_only.yaml, friction = 0.994 calibrated): chi-square 398.9 for 9 residuals (8 degrees of freedom, p = 3.1e-81). The simulated axial strain at peak (pre-peak) is 0.023 above the measurement at 6.25 kPa (z = -1.4) and 0.032 above the measurement at 25 kPa (z = -2.0). The simulated peak deviatoric stress (peak) is 67 % below the measurement at 6.25 kPa (z = 10.6) and 63 % below the measurement at 25 kPa (z = 9.5). The simulated residual deviatoric stress (softening / residual) is 54 % above the measurement at 6.25 kPa (z = -4.2) and 23 % below the measurement at 25 kPa (z = 2.6)."
conclusion: "Missing: friction between the grains and the loading plates / lateral boundary. With boundary friction 0.6, friction 1 the held-out rms residual falls from 5.33 to 4.14 noise units (x 1.3), AIC by 99.0; next rolling_resistance (held-out chi-square 172.5)."
baseline:
  friction: {value: 0.99433186657968875, lower: 0.99433186657968875, upper: 0.99433186657968875}
  chi2: 254.91113648475761
  dof: 8
  p_value: 3.1464230997466341e-81
  aic: 256.91113648475761
  heldout_rms_z: 5.3289863464722149
after:
  chi2: 209.77170775750929
  heldout_rms_z: 4.1427526781358948
simulation_scatter:
  secant_modulus_pa: 0.052392316373686125
  axial_strain_at_peak: 0.013881772909704521
  peak_deviatoric_stress_pa: 0.078754323190785291
  residual_deviatoric_stress_pa: 0.077188311607493995
  volumetric_strain_end: 0.0028032984474490553
candidates:
  - name: boundary_friction
    status: winner
    screening_gain: 112.26958933032044
    screening_cosine: 0.6638907364593174
    strength: 0.59999999999999998
    aic: 157.86735010663429
    heldout_rms_z: 4.1427526781358948
    why: ""
  - name: rolling_resistance
    status: fitted
    screening_gain: 177.6539212658075
    screening_cosine: 0.83482028702041
    strength: 0.18770899089481954
    aic: 139.00469356263596
    heldout_rms_z: 4.3779765649109459
    why: held-out chi-square 172.5 vs the winner's 154.5
  - name: adhesion
    status: screened
    screening_gain: 91.877746987993675
    screening_cosine: 0.60035863826889024
    why: "not fitted: screening gain 91.9 below the 2 fitted"
  - name: stiffness
    status: screened
    screening_gain: 85.288491818114849
    screening_cosine: -0.79585639540757258
    why: "not fitted: screening gain 85.3 below the 2 fitted"
  - name: damping
    status: screened
    screening_gain: 25.631718990554809
    screening_cosine: -0.31729221717354594
    why: "not fitted: screening gain 25.6 below the 2 fitted"
  - name: cementation
    status: screened
    screening_gain: -0
    screening_cosine: -0.31921744967798343
    why: "not fitted: screening gain -0.0 below the 2 fitted"
  - name: size_distribution
    status: screened
    screening_gain: 0
    screening_cosine: 0
    why: "not fitted: screening gain 0.0 below the 2 fitted"
  - name: stiffness_law
    status: screened
    screening_gain: -214.58653934352395
    screening_cosine: -0.63738344997582508
    why: "not fitted: screening gain -214.6 below the 2 fitted"
  - name: clumps
    status: unavailable
    why: the triaxial protocol fills spheres only (clumps exist in the angle-of-repose protocol)
approximations:
  - the baseline's youngs_modulus is set to 5e+07 for the simulations
  - the baseline's inertial_number is set to 0.005 for the simulations
  - the baseline's max_axial_strain is set to 0.06 for the simulations
  - "triax-6.25k: sample 70 x 35 mm (the recording's x 0.5)"
  - "triax-12.5k: sample 70 x 35 mm (the recording's x 0.5)"
  - "triax-25k: sample 70 x 35 mm (the recording's x 0.5)"
timings:
  - {phase: baseline design, seconds: 401.41431529800002, runs: 12}
  - {phase: noise (baseline at other packing seeds), seconds: 289.89465726899999, runs: 9}
  - {phase: screening (8 candidates), seconds: 1091.940826538, runs: 24}
  - {phase: fit rolling_resistance, seconds: 345.717872355, runs: 18}
  - {phase: fit boundary_friction, seconds: 227.14563932499999, runs: 18}
  - {phase: refit boundary_friction re-simulated, seconds: 94.460152174000001, runs: 9}
runs: 90
failed_runs: 3
seconds: 2460.9873726390001

