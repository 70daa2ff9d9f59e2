# Hertz-Mindlin with JKR adhesion, the composition of seed 000 (FJS-1 with multi-sphere particles).
normal: hertz                    # hysteretic_linear | linear_dashpot | hertz; default hertz
damping: restitution             # none | restitution | seed001 (hertz only); default restitution
tangential: mindlin_history      # none | mindlin_deresiewicz | linear_coulomb | mindlin_history; default mindlin_history
rolling: epsd2                   # none | linear_spring_limit | epsd2; default none
adhesion: jkr                    # none | jkr (hertz only) | distance_fraction; default none
bond: none                       # none; default none
