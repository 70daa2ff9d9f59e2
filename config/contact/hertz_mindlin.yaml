# Hertz-Mindlin with incremental tangential history and EPSD2 rolling resistance, as in LIGGGHTS'
# granular/hertz/history + rolling_friction epsd2 (the reference engine of bench/).
normal: hertz                    # hysteretic_linear | linear_dashpot | hertz; default hertz
damping: restitution             # none | restitution | seed001 (hertz only); default restitution
tangential: mindlin_history      # none | mindlin_deresiewicz | linear_coulomb | mindlin_history; default mindlin_history
rolling: epsd2                   # none | linear_spring_limit | epsd2; default none
adhesion: none                   # none | jkr (hertz only) | distance_fraction; default none
bond: none                       # none; default none
