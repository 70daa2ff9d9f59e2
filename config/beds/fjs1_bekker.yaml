# A soil bin for Bekker's plate-sinkage fit on the calibrated FJS-1 material: plates of 13 and 18
# grains across (40 and 55 mm at d50 3 mm), the scale at which the pressure-sinkage curve of a
# granular bed takes a power-law form (config/beds/fjs1_terramechanics.yaml's 72 mm bin holds
# plates of 5-8 grains only; bench/results/terramechanics/README.md). 200 x 200 mm, 80 mm deep:
# the 55 mm plate is 72 mm from each wall and its base, at 18 mm of sinkage, 62 mm (1.1 plate
# widths) above the floor; about 110,000 grains. Prepared and pushed by
# bench/results/terramechanics/bekker_large/run.sh. Every key is described in
# config/beds/fjs1_terramechanics.yaml and config/beds/default.yaml.
material: ../materials/fjs1_calibrated.yaml  # path of the calibrated material file (what regolith_aor --calibrate writes), relative to this file; required
force: false                 # -, true: prepare even when the grains' d50 is outside particles.scale_tolerance of the calibration's; default false
bin:                         # the soil bin's inside; required
  length: 0.200              # m
  width: 0.200               # m
  depth: 0.080               # m
particles:
  size_distribution:         # world/size_distribution (type, units, ...); default: the material file's, else monodisperse at its d50
    type: uniform            # number basis: diameters uniform in [min, max]
    units: mm
    min: 2.5
    max: 3.5
  scale_tolerance: 2.0       # -, largest ratio between this bed's d50 and the calibration's d50 (either way), >= 1; default 2
  # shape: sphere           # sphere | path of a clump template or shape-class mix (config/clumps/), relative to this file; clumps take one equivalent diameter (a monodisperse distribution, or none: the material's d50); default: the material's particles.shape, which a different shape must match unless force: true
gravity: earth               # m/s^2: earth (9.81) | moon (1.62) | mars (3.71) along -z, or [gx, gy, gz] with gz < 0; default earth
seed: 1                      # -, seeds the pluviation (each layer's positions and sizes), >= 0; default 1
threads: 2                   # -, OpenMP threads (the same count gives the same bits)
time_step_safety: 0.2        # -, time step as a fraction of the critical time step of the smallest grain, (0, 0.5]; default 0.2
pluviation:                  # grains rained in layer by layer
  drop_height: 0.05          # m, grains reach the deposit at the speed of a free fall from this height, sqrt(2 g h), >= 0; default 0.05
  deposition_rate: 200       # kg/(m^2 s), solid mass rained per unit bin area and time, > 0; default 100 (200 here: half the rain time)
  layer_thickness: 0         # m, thickness of each inserted layer, >= 0; 0 = 2 largest grain diameters; default 0
  layer_volume_fraction: 0.25  # -, solid fraction of an inserted layer, (0, 0.35]; default 0.25
  overfill: 1.15             # -, rain until the deposit reaches this x bin.depth (levelling cuts the rest), [1, 3]; default 1.15
settling:                    # after pluviation, after compaction and after levelling
  kinetic_energy_per_grain: 1.0e-10  # J, settled below this mean kinetic energy per grain (spin about z left out), > 0; default 1e-10
  min_time: 0.05             # s, settle at least this long, >= 0; default 0.05
  max_time: 1.0              # s, stop (with a warning in the stats) after this long, >= min_time; default 2
compaction:                  # a plate pressed down on the deposit, then lifted
  enabled: false             # -, true: compact before levelling; default false (the loose deposit is lunar-like already)
  target_bulk_density: 0     # kg/m^3, press until the grains under the plate reach it, >= 0; 0 = press to target_pressure; default 0
  target_pressure: 0         # Pa, press until the plate carries this pressure (when target_bulk_density is 0), >= 0; default 0
  speed: 0.02                # m/s, plate speed down and up, > 0; default 0.02
  max_time: 2.0              # s, stop pressing (with a warning) after this long, > 0; default 2
levelling:
  enabled: true              # -, remove the grains whose centre lies above bin.depth, then settle; default true
recycling:                   # the window that follows a body on long drives (terrain/bed_window.hpp)
  enabled: false             # -, true: the single-wheel run (regolith_wheel) follows the wheel with a BedWindow; default false
  window_length: 0           # m, the window is the bin itself: 0 or bin.length; default 0
  slab: 0                    # m moved per shift, < bin.length / 2; 0 = a tenth of bin.length, at least 3 largest grain diameters; default 0
  behind: 0                  # m of bed kept behind the followed point, >= 0; 0 = a quarter of the window; default 0
height_map_resolution: 0     # m, cell of the stats' height map, >= 0; 0 = the grains' d50; default 0
