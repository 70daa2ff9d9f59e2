# The contact composition seed 001 recommends (section 3.2): Hertzian spring-dashpot normal force,
# linear-spring Coulomb-limit tangential force, linear-spring rolling limit, distance-fraction
# adhesion. Every key is a sub-model name from src/core/contact/registry.cpp.
normal: hertz                    # hysteretic_linear | linear_dashpot | hertz; default hertz
damping: restitution             # none | restitution | seed001 (hertz only); default restitution
tangential: linear_coulomb       # none | mindlin_deresiewicz (hertz only) | linear_coulomb | mindlin_history; default mindlin_history
rolling: linear_spring_limit     # none | linear_spring_limit | epsd2; default none
adhesion: distance_fraction      # none | jkr (hertz only) | distance_fraction; default none
bond: none                       # none; default none
