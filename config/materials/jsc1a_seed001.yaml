# JSC-1A lunar regolith simulant as modelled in seed 001 (Table 1: bulk properties; Table 2:
# particle-particle interaction). Spheres of one size; 1.5 mm was that paper's chosen diameter.
# A material file holds one entry of `materials:` in a world file, which names it by path:
#   materials: [materials/jsc1a_seed001.yaml, ...]
name: jsc1a                  # name that walls, particle blocks and interaction pairs refer to
density: 2900                # kg/m^3, solid grain density (bulk density 1740); default 2900
youngs_modulus: 45.0e6       # Pa, > 0; reduced from the mineral's for a practical time step; default 45e6
poisson_ratio: 0.5           # -, in (-1, 0.5]; default 0.3
interaction:                 # this material against itself (particle-particle); unset keys: interactions.default
  restitution: 0.2           # -, normal coefficient of restitution in (0, 1]; default 0.5
  friction: 0.7              # -, Coulomb (static = dynamic) friction, >= 0; default 0.5
  rolling_friction: 0.0      # -, rolling resistance f_r, >= 0 (not in Table 2; Morris range 0.2-0.8); default 0
  tangential_stiffness_ratio: 1.0  # -, r_K = K_T / K_n (eq. 20), > 0; default 1
  hysteretic_lambda: 0.001   # -, lambda of the hysteretic law (eq. 2), in [0, 1]; default 0.001
  surface_energy: 0.0        # J/m^2, JKR surface energy gamma, >= 0; default 0
  adhesive_distance: 1.0e-4  # m, delta_adh: gap over which adhesion acts, >= 0; default 0
  adhesive_force_fraction: 0.2  # -, f_adh: adhesive force = f_adh K_n delta_adh, >= 0; default 0
