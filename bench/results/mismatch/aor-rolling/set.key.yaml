# The label of a concealed recording set: what made it. The analysis never reads this file.
set: bench/results/mismatch/aor-rolling/set
test: angle_of_repose
mechanism: rolling_resistance
strength: 0.3
parameter: rolling_friction (-), EPSD2 law (triaxial), linear spring with limit (angle of repose)
friction: 0.5
seed: 21
noise_seed: 77
angle_noise_deg: 1
particles: 2000
angles_deg: [24.61101699513078, 24.05257155938482, 23.73420256929697, 22.439081749900552, 22.879535861606225, 23.207235264998307]

