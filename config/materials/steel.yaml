# Structural steel for plates, cylinders and funnels (boundaries). Its interaction with a grain
# material is a pair in `interactions.pairs` of the world file (seed 001 gives it as
# "particle-boundary").
name: steel                  # referred to by walls' `material:`
density: 7850                # kg/m^3, > 0; default 2900
youngs_modulus: 200.0e9      # Pa, > 0; default 45e6
poisson_ratio: 0.3           # -, in (-1, 0.5]; default 0.3
