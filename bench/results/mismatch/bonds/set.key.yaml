# The label of a concealed recording set: what made it. The analysis never reads this file.
set: bench/results/mismatch/bonds/set
mechanism: cementation
strength: 4000
parameter: bond strength (Pa), normal = shear strength
friction: 0.5
seed: 24
noise_seed: 7
relative_noise: 0.03
strain_noise: 0.001
particles: 361

