recording_set: ../set/manifest.yaml
protocol: angle_of_repose
baseline_material: ../../../../../test/data/mismatch/aor_friction_only.yaml
verdict: rolling_resistance
winner: rolling_resistance
strength: 0.25767938996194573
sentence: "Baseline (test/data/mismatch/aor_friction_only.yaml, friction = 0.708 calibrated): chi-square 189.3 for 6 residuals (5 degrees of freedom, p = 5.4e-39). The simulated angle of repose (slope) is 5.7 deg below the measurement at 1.62 m/s^2, d50 3 mm (z = 5.2) and 6.8 deg below the measurement at 9.81 m/s^2, d50 3 mm (z = 6.2). The shortfall grows as the gravity m s2 rises (correlation of z with ln gravity m s2 0.80)."
conclusion: "Missing: rolling resistance (the usual stand-in for grain shape and surface roughness). With rolling friction 0.258, friction 0.944 the held-out rms residual falls from 5.18 to 0.71 noise units (x 7.3), AIC by 157.2; next stiffness (held-out chi-square 135.2)."
baseline:
  friction: {value: 0.707588210208007, lower: 0.707588210208007, upper: 0.707588210208007}
  chi2: 160.24366087117758
  dof: 5
  p_value: 5.4462990320811898e-39
  aic: 162.24366087117758
  heldout_rms_z: 5.1794154564327011
after:
  chi2: 1.0713261058628021
  heldout_rms_z: 0.71264658371676259
simulation_scatter:
  angle_of_repose_deg: 0.38207283693348398
candidates:
  - name: rolling_resistance
    status: winner
    screening_gain: 156.98601371418562
    screening_cosine: 0.98978314009505064
    strength: 0.25767938996194573
    aic: 5.0356680694340703
    heldout_rms_z: 0.71264658371676259
    why: ""
  - name: stiffness
    status: fitted
    screening_gain: 44.527615819413697
    screening_cosine: 0.71203751794262937
    strength: 4
    aic: 138.34081611660488
    heldout_rms_z: 4.7476936934943135
    why: held-out chi-square 135.2 vs the winner's 3.0
  - name: damping
    status: screened
    screening_gain: 6.4785422866963005
    screening_cosine: -0.21847911363005584
    why: "not fitted: screening gain 6.5 below the 2 fitted"
  - name: size_distribution
    status: screened
    screening_gain: -0
    screening_cosine: -0.94489465973766884
    why: "not fitted: screening gain -0.0 below the 2 fitted"
approximations:
  []
timings:
  - {phase: baseline design, seconds: 242.102072491, runs: 24}
  - {phase: noise (baseline at other packing seeds), seconds: 145.55101741499999, runs: 12}
  - {phase: screening (4 candidates), seconds: 497.54389815399998, runs: 24}
  - {phase: fit rolling_resistance, seconds: 672.12051378800004, runs: 36}
  - {phase: fit stiffness, seconds: 797.88219065500004, runs: 36}
  - {phase: refit rolling_resistance re-simulated, seconds: 81.074912746999999, runs: 12}
runs: 144
failed_runs: 0
seconds: 2437.0909348300002

