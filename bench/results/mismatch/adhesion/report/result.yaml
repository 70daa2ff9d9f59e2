recording_set: ../set/manifest.yaml
protocol: triaxial
baseline_material: ../../../../../test/data/mismatch/tiny_friction_only.yaml
verdict: rolling_resistance
winner: rolling_resistance
strength: 0.12183234766052203
sentence: "Baseline (test/data/mismatch/tiny_friction_only.yaml, friction = 0.532 calibrated): chi-square 205.2 for 20 residuals (19 degrees of freedom, p = 3.1e-33). The simulated secant modulus (initial stiffness) is 20 % below the measurement at 5 kPa (z = 2.4) and 4.8 % above the measurement at 40 kPa (z = -0.4). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.94). The simulated axial strain at peak (pre-peak) is 0.011 below the measurement at 5 kPa (z = 5.8) and 9.3e-05 below the measurement at 40 kPa (z = 0.0). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.76). The simulated peak deviatoric stress (peak) is 17 % below the measurement at 5 kPa (z = 3.4) and 20 % above the measurement at 40 kPa (z = -3.4). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.96). The simulated residual deviatoric stress (softening / residual) is 18 % below the measurement at 5 kPa (z = 3.5) and 13 % above the measurement at 40 kPa (z = -2.1). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.94). The simulated volumetric strain end (dilatancy) is 0.0046 below the measurement at 5 kPa (z = 3.0) and 0.0005 above the measurement at 40 kPa (z = -0.3). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.98)."
conclusion: "Missing: rolling resistance (the usual stand-in for grain shape and surface roughness). With rolling friction 0.122, friction 0.385 the held-out rms residual falls from 2.98 to 1.42 noise units (x 2.1), AIC by 115.4; next rolling_resistance+cementation (held-out chi-square 36.4). Re-run at that answer the recordings stay beyond noise (chi-square 42.9 for 20 residuals, p = 0.00084): it explains a part of the mismatch, not all of it."
baseline:
  friction: {value: 0.53220953870299448, lower: 0.53220953870299448, upper: 0.53220953870299448}
  chi2: 149.00649920315198
  dof: 19
  p_value: 3.1100135339866667e-33
  aic: 151.00649920315198
  heldout_rms_z: 2.9799219659923155
after:
  chi2: 42.857616962390331
  heldout_rms_z: 1.4213904496659384
simulation_scatter:
  secant_modulus_pa: 0.068398328275185993
  axial_strain_at_peak: 0.0014648530287687518
  peak_deviatoric_stress_pa: 0.039630642373847988
  residual_deviatoric_stress_pa: 0.043564089086736479
  volumetric_strain_end: 0.001317566709456112
candidates:
  - name: rolling_resistance
    status: winner
    screening_gain: 108.65305343976787
    screening_cosine: 0.85392231358946447
    strength: 0.12183234766052203
    aic: 35.618142764797383
    heldout_rms_z: 1.4213904496659384
    why: ""
  - name: rolling_resistance+cementation
    status: fitted
    strengths:
      rolling_resistance: 0.14410210732164594
      cementation: 1535.5736539405082
    strength: 0.14410210732164594
    aic: 39.20166303561264
    heldout_rms_z: 1.349550288337809
    why: AIC gain -3.6 over rolling_resistance alone is below 6.0
  - name: boundary_friction
    status: fitted
    screening_gain: 57.499736607151704
    screening_cosine: 0.62119839067649818
    strength: 0.3214809854643163
    aic: 64.801686276333797
    heldout_rms_z: 1.5468253013937994
    why: held-out chi-square 47.9 vs the winner's 40.4
  - name: damping
    status: screened
    screening_gain: 57.097132158942031
    screening_cosine: 0.61901980191046901
    why: "not fitted: screening gain 57.1 below the 2 fitted"
  - name: adhesion
    status: screened
    screening_gain: 45.959133333104219
    screening_cosine: 0.55537114223023465
    why: "not fitted: screening gain 46.0 below the 2 fitted"
  - name: size_distribution
    status: screened
    screening_gain: 43.803562537573193
    screening_cosine: 0.54219075843615783
    why: "not fitted: screening gain 43.8 below the 2 fitted"
  - name: stiffness
    status: screened
    screening_gain: 14.282656311076044
    screening_cosine: -0.30960066665004671
    why: "not fitted: screening gain 14.3 below the 2 fitted"
  - name: cementation
    status: screened
    screening_gain: 0.32398801430751079
    screening_cosine: 0.046629618935704387
    why: "not fitted: screening gain 0.3 below the 2 fitted"
  - name: stiffness_law
    status: screened
    screening_gain: -681.64141750146905
    screening_cosine: -0.01472445213078849
    why: "not fitted: screening gain -681.6 below the 2 fitted"
  - name: clumps
    status: unavailable
    why: the triaxial protocol fills spheres only (clumps exist in the angle-of-repose protocol)
approximations:
  - the baseline's youngs_modulus is set to 2e+07 for the simulations
  - the baseline's inertial_number is set to 0.005 for the simulations
  - the baseline's max_axial_strain is set to 0.05 for the simulations
  - the baseline's gravity is set to 9.81 for the simulations
  - the baseline's porosity is set to 0.42 for the simulations
timings:
  - {phase: baseline design, seconds: 6.0537916789999997, runs: 16}
  - {phase: noise (baseline at other packing seeds), seconds: 4.6006017379999999, runs: 12}
  - {phase: screening (8 candidates), seconds: 25.532497468999999, runs: 32}
  - {phase: fit rolling_resistance, seconds: 9.2948954229999998, runs: 24}
  - {phase: fit rolling_resistance re-simulated, seconds: 5.0528831299999997, runs: 12}
  - {phase: fit boundary_friction, seconds: 9.3084985590000002, runs: 24}
  - {phase: fit boundary_friction re-simulated, seconds: 4.6374748480000001, runs: 12}
  - {phase: pair partners at rolling_resistance's answer (6 candidates), seconds: 20.447399524000001, runs: 24}
  - {phase: fit the pair rolling_resistance+cementation, seconds: 18.495227585999999, runs: 48}
  - {phase: fit the pair rolling_resistance+cementation re-simulated, seconds: 4.7757822389999998, runs: 12}
runs: 216
failed_runs: 0
seconds: 108.85567779599999

