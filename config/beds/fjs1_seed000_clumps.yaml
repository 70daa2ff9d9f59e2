# A small bin of seed 000's clumps (config/materials/fjs1_seed000_clumps.yaml: the four CT shape
# classes in equal numbers, Hertz-Mindlin + JKR at the paper's calibrated point), at 2 mm
# equivalent diameter (twice the paper's 1 mm: the scale tolerance), in a 50 x 40 mm bin 16 mm
# deep: a clump bed to try plates, wheels and rviz on (doc/terrain.md, "Beds of clumps"). 6,062
# clumps rained in, 4,370 (21,724 spheres) after levelling, porosity 0.429 (core 0.410), bulk
# density 776 kg/m^3 (grains of 1360 kg/m^3); 0.57 s simulated at a 3.0 us step, 691 s of CPU,
# 10.4 min wall beside another two-thread job on a 2-core machine, 2 threads (2026-12-25,
# `regolith_bed --config config/beds/fjs1_seed000_clumps.yaml --out out/clump_bed`).
# Read by regolith::read_bed_description (terrain/bed_description.hpp); every key is optional
# unless marked required; an unknown key or a bad value is an error naming file, line and key.
# Frame "bed": floor z = 0, x from 0 to length, y from -width/2 to width/2, z up.
material: ../materials/fjs1_seed000_clumps.yaml  # path of the calibrated material file (what regolith_aor --calibrate writes), relative to this file; required
force: false                 # -, true: prepare even when the grains' d50 is outside particles.scale_tolerance of the calibration's; default false
bin:                         # the soil bin's inside; required
  length: 0.05               # m, along +x, > 0 and >= 4 largest grain diameters; required
  width: 0.04                # m, along y, > 0 and >= 4 largest grain diameters; required
  depth: 0.016               # m, surface height after levelling, >= 4 largest grain diameters; required
particles:
  size_distribution:         # clumps take one equivalent diameter: monodisperse (or none: the material's d50)
    type: monodisperse
    units: mm
    diameter: 2.0
  scale_tolerance: 2.0       # -, largest ratio between this bed's d50 and the calibration's d50 (either way), >= 1; default 2
  # shape: ../clumps/fjs1_mix.yaml  # sphere | path of a clump template or shape-class mix (config/clumps/), relative to this file; clumps take one equivalent diameter (a monodisperse distribution, or none: the material's d50); default: the material's particles.shape, which a different shape must match unless force: true
gravity: earth               # m/s^2: earth (9.81) | moon (1.62) | mars (3.71) along -z, or [gx, gy, gz] with gz < 0; default earth
seed: 1                      # -, seeds the pluviation (each layer's positions and sizes), >= 0; default 1
threads: 2                   # -, OpenMP threads, in [1, 256]; the same count gives the same bits; default 2
time_step_safety: 0.2        # -, time step as a fraction of the critical time step of the smallest grain, (0, 0.5]; default 0.2
pluviation:                  # grains rained in layer by layer
  drop_height: 0.05          # m, grains reach the deposit at the speed of a free fall from this height, sqrt(2 g h), >= 0; default 0.05
  deposition_rate: 100       # kg/(m^2 s), solid mass rained per unit bin area and time, > 0; default 100
  layer_thickness: 0         # m, thickness of each inserted layer, >= 0; 0 = 2 largest grain diameters; default 0
  layer_volume_fraction: 0.25  # -, solid fraction of an inserted layer, (0, 0.35]; default 0.25
  overfill: 1.15             # -, rain until the deposit reaches this x bin.depth (levelling cuts the rest), [1, 3]; default 1.15
settling:                    # after pluviation, after compaction and after levelling
  kinetic_energy_per_grain: 1.0e-10  # J, settled below this mean kinetic energy per grain (spin about z left out), > 0; default 1e-10
  min_time: 0.05             # s, settle at least this long, >= 0; default 0.05
  max_time: 2.0              # s, stop (with a warning in the stats) after this long, >= min_time; default 2
compaction:                  # a plate pressed down on the deposit, then lifted
  enabled: false             # -, true: compact before levelling; default false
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
  behind: 0                  # m of bed kept behind the followed point, >= 0 (behind a wheel: five wheel radii or more); 0 = a quarter of the window; default 0
height_map_resolution: 0     # m, cell of the stats' height map, >= 0; 0 = the grains' d50; default 0
