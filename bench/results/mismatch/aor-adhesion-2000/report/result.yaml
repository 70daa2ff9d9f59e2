recording_set: ../set/manifest.yaml
protocol: angle_of_repose
baseline_material: ../../../../../test/data/mismatch/aor_rolling_spheres.yaml
verdict: adhesion
winner: adhesion
strength: 0.031707307975678799
sentence: "Baseline (test/data/mismatch/aor_rolling_spheres.yaml, friction = 0.744 calibrated): chi-square 62.8 for 6 residuals (5 degrees of freedom, p = 3.2e-12). The simulated angle of repose (slope) is 7.9 deg below the measurement at 1.62 m/s^2, d50 3 mm (z = 5.6) and 2.6 deg below the measurement at 9.81 m/s^2, d50 3 mm (z = 1.8). The shortfall grows as the gravity falls (correlation of z with ln gravity -0.75)."
conclusion: "Missing: contact adhesion (van der Waals / electrostatic cohesion between grains). With adhesion strength 0.0317 (surface energy J/m^2 for JKR), friction 0.528 the held-out rms residual falls from 3.01 to 0.41 noise units (x 7.4), AIC by 50.0; next damping (held-out chi-square 23.9)."
baseline:
  friction: {value: 0.7443282261989711, lower: 0.7443282261989711, upper: 0.7443282261989711}
  chi2: 53.786423822687155
  dof: 5
  p_value: 3.2184812975837273e-12
  aic: 55.786423822687155
  heldout_rms_z: 3.0067164128145425
after:
  chi2: 2.0442212292260384
  heldout_rms_z: 0.4077117773965579
simulation_scatter:
  angle_of_repose_deg: 0.81991959955777483
candidates:
  - name: adhesion
    status: winner
    screening_gain: 48.972976653332353
    screening_cosine: 0.95420550140333427
    strength: 0.031707307975678799
    aic: 5.7511430577055265
    heldout_rms_z: 0.4077117773965579
    why: ""
  - name: damping
    status: fitted
    screening_gain: 16.546622236750828
    screening_cosine: -0.55863631104612976
    strength: 0.099999999999999978
    aic: 27.796330243433331
    heldout_rms_z: 1.9976512913758371
    why: held-out chi-square 23.9 vs the winner's 1.0
  - name: stiffness
    status: screened
    screening_gain: 6.3498254175309885
    screening_cosine: -0.43095384773621048
    why: "not fitted: screening gain 6.3 below the 2 fitted"
  - name: size_distribution
    status: screened
    screening_gain: -0
    screening_cosine: -0.95552653675425436
    why: "not fitted: screening gain -0.0 below the 2 fitted"
  - name: boundary_friction
    status: unavailable
    why: the baseline's plate and walls already have friction 0.5
approximations:
  []
timings:
  - {phase: baseline design, seconds: 64.088450746000007, runs: 24}
  - {phase: noise (baseline at other packing seeds), seconds: 32.319551218999997, runs: 12}
  - {phase: screening (4 candidates), seconds: 118.6599781, runs: 24}
  - {phase: fit adhesion, seconds: 309.58543005500002, runs: 36}
  - {phase: fit adhesion re-simulated, seconds: 108.37451249999999, runs: 12}
  - {phase: fit damping, seconds: 106.338452155, runs: 36}
  - {phase: fit damping re-simulated, seconds: 31.197383793, runs: 12}
runs: 156
failed_runs: 3
seconds: 770.837956545

