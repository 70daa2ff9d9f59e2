# The label of a concealed recording set: what made it. The analysis never reads this file.
set: bench/results/mismatch/aor-adhesion/set
test: angle_of_repose
mechanism: adhesion
strength: 0.05
parameter: surface_energy (J/m^2) with the Hertz normal law (JKR); adhesive_force_fraction (-) with linear laws
friction: 0.5
seed: 31
noise_seed: 91
angle_noise_deg: 1
particles: 500
angles_deg: [18.65018335447585, 19.65381984666958, 20.124537659201202, 18.084169912460787, 22.748698147435636, 16.56669030623469]

