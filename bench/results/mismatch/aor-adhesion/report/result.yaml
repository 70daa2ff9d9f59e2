recording_set: ../set/manifest.yaml
protocol: angle_of_repose
baseline_material: ../../../../../test/data/mismatch/aor_friction_only.yaml
verdict: rolling_resistance
winner: rolling_resistance
strength: 0.1210000092859609
sentence: "Baseline (test/data/mismatch/aor_friction_only.yaml, friction = 0.63 calibrated): chi-square 31.2 for 6 residuals (5 degrees of freedom, p = 8.7e-06). The simulated angle of repose (slope) is 1.4 deg below the measurement at 9.81 m/s^2, d50 3 mm (z = 1.2) and 3.2 deg below the measurement at 9.81 m/s^2, d50 4.5 mm (z = 2.7)."
conclusion: "Missing: rolling resistance (the usual stand-in for grain shape and surface roughness). With rolling friction 0.121, friction 0.38 the held-out rms residual falls from 2.22 to 1.37 noise units (x 1.6), AIC by 6.4; next rolling_resistance+stiffness (held-out chi-square 18.9)."
baseline:
  friction: {value: 0.62955067071076898, lower: 0.62955067071076898, upper: 0.62955067071076898}
  chi2: 28.386267387095568
  dof: 5
  p_value: 8.6953045471557965e-06
  aic: 30.386267387095568
  heldout_rms_z: 2.219065222579844
after:
  chi2: 21.883158347972572
  heldout_rms_z: 1.3668500283408622
simulation_scatter:
  angle_of_repose_deg: 0.51850006574325058
candidates:
  - name: rolling_resistance
    status: winner
    screening_gain: 21.181146111994494
    screening_cosine: 0.86381468603866929
    strength: 0.1210000092859609
    aic: 23.970178638025331
    heldout_rms_z: 1.3668500283408622
    why: ""
  - name: rolling_resistance+stiffness
    status: fitted
    strengths:
      rolling_resistance: 0.1210000092859609
      stiffness: 1.0000000000000002
    strength: 0.1210000092859609
    aic: 28.070902198936949
    heldout_rms_z: 1.7767576867961923
    why: AIC gain -4.1 over rolling_resistance alone is below 6.0
  - name: stiffness
    status: fitted
    screening_gain: 19.321954803863569
    screening_cosine: 0.825033125970287
    strength: 3.70460287227657
    aic: 25.333747315877691
    heldout_rms_z: 1.900073953742204
    why: AIC gain 5.1 over the baseline is below 6.0
  - name: damping
    status: screened
    screening_gain: 18.087355017958824
    screening_cosine: -0.80072884513548859
    why: "not fitted: screening gain 18.1 below the 2 fitted"
  - name: adhesion
    status: screened
    screening_gain: -0
    screening_cosine: -0.35311557102266494
    why: "not fitted: screening gain -0.0 below the 2 fitted"
approximations:
  []
timings:
  - {phase: baseline design, seconds: 17.967610445999998, runs: 24}
  - {phase: noise (baseline at other packing seeds), seconds: 8.4033238430000008, runs: 12}
  - {phase: screening (4 candidates), seconds: 24.620198039999998, runs: 24}
  - {phase: fit rolling_resistance, seconds: 25.715785861000001, runs: 36}
  - {phase: fit rolling_resistance re-simulated, seconds: 9.3429412420000002, runs: 12}
  - {phase: fit stiffness, seconds: 38.19320364, runs: 36}
  - {phase: fit stiffness re-simulated, seconds: 13.041794366, runs: 12}
  - {phase: fit the pair rolling_resistance+stiffness, seconds: 78.185831911999998, runs: 72}
  - {phase: fit the pair rolling_resistance+stiffness re-simulated, seconds: 8.7370489039999999, runs: 12}
runs: 240
failed_runs: 0
seconds: 224.660266871

