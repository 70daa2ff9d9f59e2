recording_set: ../set/manifest.yaml
protocol: angle_of_repose
baseline_material: ../../../../../test/data/mismatch/aor_friction_only.yaml
verdict: adhesion
winner: adhesion
strength: 0.080117420984448795
sentence: "Baseline (test/data/mismatch/aor_friction_only.yaml, friction = 0.66 calibrated): chi-square 21.3 for 6 residuals (5 degrees of freedom, p = 0.00073). The simulated angle of repose (slope) is 1.8 deg below the measurement at 9.81 m/s^2, d50 3 mm (z = 1.2) and 2.9 deg below the measurement at 9.81 m/s^2, d50 4.5 mm (z = 2.0)."
conclusion: "Missing: contact adhesion (van der Waals / electrostatic cohesion between grains). With adhesion strength 0.0801 (surface energy J/m^2 for JKR), friction 0.741 the held-out rms residual falls from 1.86 to 1.10 noise units (x 1.7), AIC by 11.2; next rolling_resistance (held-out chi-square 14.0)."
baseline:
  friction: {value: 0.65957675974581687, lower: 0.65957675974581687, upper: 0.65957675974581687}
  chi2: 20.487107311857475
  dof: 5
  p_value: 0.00072568734326497095
  aic: 22.487107311857475
  heldout_rms_z: 1.8647579355257831
after:
  chi2: 7.5341340929636118
  heldout_rms_z: 1.1009928725786164
simulation_scatter:
  angle_of_repose_deg: 1.0060346285430994
candidates:
  - name: adhesion
    status: winner
    screening_gain: 10.915981688654227
    screening_cosine: 0.74318773652738446
    strength: 0.080117420984448795
    aic: 11.263671459247679
    heldout_rms_z: 1.1009928725786164
    why: ""
  - name: rolling_resistance
    status: fitted
    screening_gain: 15.337216697280246
    screening_cosine: 0.86523276217452827
    strength: 0.13529678619720584
    aic: 20.448143974333593
    heldout_rms_z: 1.5281786338313976
    why: AIC gain 2.0 over the baseline is below 6.0
  - name: damping
    status: screened
    screening_gain: 6.9958413963015573
    screening_cosine: -0.58435889118653872
    why: "not fitted: screening gain 7.0 below the 2 fitted"
  - name: stiffness
    status: screened
    screening_gain: 0.80541845425786207
    screening_cosine: 0.19827614520768055
    why: "not fitted: screening gain 0.8 below the 2 fitted"
approximations:
  []
timings:
  - {phase: baseline design, seconds: 56.946409631000002, runs: 72}
  - {phase: noise (baseline at other packing seeds), seconds: 18.255299474000001, runs: 24}
  - {phase: screening (4 candidates), seconds: 84.725838214999996, runs: 72}
  - {phase: fit rolling_resistance, seconds: 106.996579264, runs: 108}
  - {phase: fit rolling_resistance re-simulated, seconds: 22.217479270999998, runs: 24}
  - {phase: fit adhesion, seconds: 250.222653509, runs: 108}
  - {phase: fit adhesion re-simulated, seconds: 52.197645590999997, runs: 24}
runs: 432
failed_runs: 4
seconds: 592.02385575100004

