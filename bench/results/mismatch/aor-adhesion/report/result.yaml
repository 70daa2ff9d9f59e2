recording_set: ../set/manifest.yaml
protocol: angle_of_repose
baseline_material: ../../../../../test/data/mismatch/aor_friction_only.yaml
verdict: unexplained
winner: ""
strength: 0
sentence: "Baseline (test/data/mismatch/aor_friction_only.yaml, friction = 0.643 calibrated): chi-square 31.2 for 6 residuals (5 degrees of freedom, p = 8.7e-06). The simulated angle of repose (slope) is 1.4 deg below the measurement at 9.81 m/s^2, d50 3 mm (z = 1.2) and 3.2 deg below the measurement at 9.81 m/s^2, d50 4.5 mm (z = 2.7)."
conclusion: "The baseline deviates beyond noise (p = 8.7e-06), but no candidate of the library explains it: none gains 6.0 in AIC and predicts held-out conditions better."
baseline:
  friction: {value: 0.64277606214233096, lower: 0.64277606214233096, upper: 0.64277606214233096}
  chi2: 8.9564751291263818
  dof: 5
  p_value: 8.6953045471557965e-06
  aic: 10.956475129126382
  heldout_rms_z: 1.2341523800594043
after:
  chi2: 0
  heldout_rms_z: 0
simulation_scatter:
  angle_of_repose_deg: 0.51850006574325058
candidates:
  - name: rolling_resistance
    status: fitted
    screening_gain: 6.1478966030830433
    screening_cosine: 0.8285042017370422
    strength: 0.052893918351358149
    aic: 9.5498455625177492
    heldout_rms_z: 1.4185617104603612
    why: AIC gain 1.4 over the baseline is below 6.0
  - name: damping
    status: screened
    screening_gain: 5.9646320636898187
    screening_cosine: -0.81606221026715642
    why: "not fitted: its signature removes only 6.0 of the chi-square (cosine with the residual pattern -0.82)"
  - name: stiffness
    status: screened
    screening_gain: 5.9150906100639524
    screening_cosine: 0.81266609065113482
    why: "not fitted: its signature removes only 5.9 of the chi-square (cosine with the residual pattern 0.81)"
  - name: adhesion
    status: screened
    screening_gain: -0
    screening_cosine: -0.12919618260587962
    why: "not fitted: its signature removes only -0.0 of the chi-square (cosine with the residual pattern -0.13)"
approximations:
  []
timings:
  - {phase: baseline design, seconds: 7.6315856899999996, runs: 24}
  - {phase: noise (baseline at other packing seeds), seconds: 3.8896397660000002, runs: 12}
  - {phase: screening (4 candidates), seconds: 11.769373849000001, runs: 24}
  - {phase: fit rolling_resistance, seconds: 13.807360558999999, runs: 36}
runs: 96
failed_runs: 0
seconds: 37.300225615999999

