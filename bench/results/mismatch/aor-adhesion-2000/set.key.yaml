# The label of a concealed recording set: what made it. The analysis never reads this file.
set: bench/results/mismatch/aor-adhesion-2000/set
test: angle_of_repose
mechanism: adhesion
strength: 0.03
parameter: surface_energy (J/m^2) with the Hertz normal law (JKR); adhesive_force_fraction (-) with linear laws
friction: 0.5
seed: 23
noise_seed: 93
angle_noise_deg: 1
particles: 2000
angles_deg: [27.738464159125318, 26.502813166852356, 28.523423283509274, 26.562215125267407, 30.170255649425833, 27.92122328607901]

