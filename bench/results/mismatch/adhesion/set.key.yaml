# The label of a concealed recording set: what made it. The analysis never reads this file.
set: bench/results/mismatch/adhesion/set
mechanism: adhesion
strength: 2
parameter: surface_energy (J/m^2) with the Hertz normal law (JKR); adhesive_force_fraction (-) with linear laws
friction: 0.5
seed: 23
noise_seed: 7
relative_noise: 0.03
strain_noise: 0.001
particles: 361

