# The rover's soil bin: calibrated FJS-1 grains (config/materials/fjs1_calibrated.yaml) at lunar
# gravity for urdf/rover.urdf (four wheels of radius 5 cm, width 4 cm, wheelbase 0.20 m, track
# 0.26 m: a footprint of 0.30 x 0.30 m over the rims). 0.70 x 0.36 m: the rover starts with its rear
# rims 3 cm from the rear wall (root link at x = 0.18 m, rover/base_pose), drives 0.3 m, and its
# front rims stop 7 cm short of the front wall; 3 cm (five grains) of bed outside each outer rim.
# Depth 24 mm, the least the rules allow (4 largest grain diameters); at 1/6 g the rover's
# 8.4 N over four wheels sinks them far less than that. Grains 5-6 mm (d50 5.5 mm, a wheel of
# 100 mm diameter spans 18 of them), 3.7 times the calibration's 1.5 mm: outside its scale
# tolerance of 2, hence force: true. Time step 22.8 us. Measured (2026-12-24,
# bench/results/rover/README.md): 60,249 grains rained, 36,632 after levelling, porosity 0.467;
# 100 s wall, 173 s CPU on 2 threads. Prepared by scripts/rover_drive.sh (regolith_bed --config ...).
# Every key is described in config/beds/default.yaml (units and defaults).
material: ../materials/fjs1_calibrated.yaml  # path of the calibrated material file, relative to this file; required
force: true                  # -, prepare although d50 = 5.5 mm is 3.7 x the calibration's 1.5 mm (tolerance 2): grains coarse enough to afford a rover-sized bin; default false
bin:                         # the soil bin's inside; required
  length: 0.70               # m, along +x; required
  width: 0.36                # m, along y; required
  depth: 0.024               # m, surface height after levelling, >= 4 largest grain diameters (24 mm); required
particles:
  size_distribution:         # world/size_distribution; default: the material file's
    type: uniform            # number basis: diameters uniform in [min, max]
    units: mm
    min: 5.0
    max: 6.0
  scale_tolerance: 2.0       # -, largest ratio between this bed's d50 and the calibration's d50; default 2 (exceeded: see force)
  # shape: sphere           # sphere | path of a clump template or shape-class mix (config/clumps/), relative to this file; clumps take one equivalent diameter (a monodisperse distribution, or none: the material's d50); default: the material's particles.shape, which a different shape must match unless force: true
gravity: moon                # m/s^2: earth | moon (1.62) | mars, along -z; default earth
seed: 1                      # -, seeds the pluviation; default 1
threads: 2                   # -, OpenMP threads; a saved bed steps with this count (the same count gives the same bits); default 2
time_step_safety: 0.2        # -, fraction of the critical time step of the smallest grain; default 0.2
pluviation:
  drop_height: 0.05          # m, impact speed sqrt(2 g h); default 0.05
  deposition_rate: 300       # kg/(m^2 s); default 100 (300 here: a third of the rain time)
  layer_thickness: 0         # m, 0 = 2 largest grain diameters; default 0
  layer_volume_fraction: 0.25  # -; default 0.25
  overfill: 1.15             # -, rain to this x bin.depth; default 1.15
settling:
  kinetic_energy_per_grain: 1.0e-9   # J, settled below this mean kinetic energy per grain; default 1e-10 (1e-9 here: a 5.5 mm grain at 2.8 mm/s, about the speed the default means for a 3 mm grain)
  min_time: 0.05             # s; default 0.05
  max_time: 0.4              # s, stop (with a warning in the stats) after this long; default 2 (0.4 here: bounds the cost)
compaction:
  enabled: false             # -, the loose deposit is lunar-like already; default false
  target_bulk_density: 0     # kg/m^3; default 0
  target_pressure: 0         # Pa; default 0
  speed: 0.02                # m/s; default 0.02
  max_time: 2.0              # s; default 2
levelling:
  enabled: true              # -, remove the grains whose centre lies above bin.depth, then settle; default true
recycling:
  enabled: false             # -, the bin holds the whole drive; default false
  window_length: 0           # m; default 0
  slab: 0                    # m; default 0
  behind: 0                  # m; default 0
height_map_resolution: 0     # m, 0 = the grains' d50; default 0
