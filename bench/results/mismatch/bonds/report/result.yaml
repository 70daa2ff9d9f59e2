recording_set: ../set/manifest.yaml
protocol: triaxial
baseline_material: ../../../../../test/data/mismatch/tiny_friction_only.yaml
verdict: cementation+boundary_friction
winner: cementation+boundary_friction
strength: 3855.6918094428947
strengths:
  cementation: 3855.6918094428947
  boundary_friction: 0.14806813257068244
sentence: "Baseline (test/data/mismatch/tiny_friction_only.yaml, friction = 0.549 calibrated): chi-square 218.4 for 20 residuals (19 degrees of freedom, p = 7.2e-36). The simulated secant modulus (initial stiffness) is 45 % below the measurement at 5 kPa (z = 6.4) and 3.1 % below the measurement at 40 kPa (z = 0.3). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.91). The simulated axial strain at peak (pre-peak) is 0.013 above the measurement at 5 kPa (z = -7.0) and 8.2e-05 below the measurement at 40 kPa (z = 0.0). The simulated peak deviatoric stress (peak) is 8.0 % below the measurement at 5 kPa (z = 1.5) and 13 % above the measurement at 40 kPa (z = -2.2). The shortfall grows as the confining stress falls (correlation of z with ln confining stress -0.92)."
conclusion: "Missing: cementation: parallel bonds between touching grains, formed at consolidation (seed 002) and friction between the grains and the loading plates / lateral boundary. With bond strength 3.86 kPa and boundary friction 0.148, friction 0.391 the held-out rms residual falls from 2.93 to 2.03 noise units (x 1.4), AIC by 137.7; next cementation (held-out chi-square 107.2)."
baseline:
  friction: {value: 0.54937356882520338, lower: 0.54937356882520338, upper: 0.54937356882520338}
  chi2: 161.86096091205786
  dof: 19
  p_value: 7.1690292263479913e-36
  aic: 163.86096091205786
  heldout_rms_z: 2.9322176207478465
after:
  chi2: 27.250134761839881
  heldout_rms_z: 2.0281145776231715
simulation_scatter:
  secant_modulus_pa: 0.062470768379804385
  axial_strain_at_peak: 0.0013893224193325198
  peak_deviatoric_stress_pa: 0.039603120130274103
  residual_deviatoric_stress_pa: 0.045894710963797256
  volumetric_strain_end: 0.0014921840980447064
candidates:
  - name: cementation+boundary_friction
    status: winner
    strengths:
      cementation: 3855.6918094428947
      boundary_friction: 0.14806813257068244
    strength: 3855.6918094428947
    aic: 26.152200200823881
    heldout_rms_z: 2.0281145776231715
    why: ""
  - name: cementation
    status: fitted
    screening_gain: 51.492524508877409
    screening_cosine: 0.56402848164698438
    strength: 4098.1126353520776
    aic: 103.1305149021035
    heldout_rms_z: 2.3153464867720186
    why: held-out chi-square 107.2 vs the winner's 82.3
  - name: boundary_friction
    status: fitted
    screening_gain: 37.390833457499809
    screening_cosine: 0.48063070898627164
    strength: 0.2081164616570734
    aic: 241.15744461395806
    heldout_rms_z: 3.7678925359910131
    why: AIC gain -77.3 over the baseline is below 6.0
  - name: adhesion
    status: screened
    screening_gain: 25.35923640552053
    screening_cosine: 0.39581935703557775
    why: "not fitted: screening gain 25.4 below the 2 fitted"
  - name: damping
    status: screened
    screening_gain: 22.773186431616399
    screening_cosine: 0.37509462733889243
    why: "not fitted: screening gain 22.8 below the 2 fitted"
  - name: stiffness
    status: screened
    screening_gain: 8.6545857618664357
    screening_cosine: -0.23123420972415945
    why: "not fitted: screening gain 8.7 below the 2 fitted"
  - name: rolling_resistance
    status: screened
    screening_gain: 1.0787182092786149
    screening_cosine: 0.081636231354526259
    why: "not fitted: screening gain 1.1 below the 2 fitted"
  - name: size_distribution
    status: screened
    screening_gain: -0
    screening_cosine: -0.32232738042100834
    why: "not fitted: screening gain -0.0 below the 2 fitted"
  - name: stiffness_law
    status: screened
    screening_gain: -515.30731049521899
    screening_cosine: 0.19093060829466821
    why: "not fitted: screening gain -515.3 below the 2 fitted"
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
  - {phase: baseline design, seconds: 6.1694761519999997, runs: 16}
  - {phase: noise (baseline at other packing seeds), seconds: 4.8621896859999998, runs: 12}
  - {phase: screening (8 candidates), seconds: 26.193897367999998, runs: 32}
  - {phase: fit cementation, seconds: 9.3187819140000006, runs: 24}
  - {phase: fit cementation re-simulated, seconds: 5.0906363710000004, runs: 12}
  - {phase: fit boundary_friction, seconds: 9.6078411910000003, runs: 24}
  - {phase: fit boundary_friction re-simulated, seconds: 4.8487408759999999, runs: 12}
  - {phase: pair partners at cementation's answer (6 candidates), seconds: 21.985406374, runs: 24}
  - {phase: fit the pair cementation+boundary_friction, seconds: 19.440650082000001, runs: 48}
  - {phase: fit the pair cementation+boundary_friction re-simulated, seconds: 4.7996902419999996, runs: 12}
runs: 216
failed_runs: 0
seconds: 112.986389348

