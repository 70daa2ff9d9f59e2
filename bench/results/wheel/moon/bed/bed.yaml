# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 7e3cf0540a6532e2
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: 7593465f33ae95f6
  threads: 1
  time: 0.2815411396338532
  steps: 24702
description:
  material: config/materials/fjs1_calibrated.yaml
  force: false
  bin:
    length: 0.1
    width: 0.04
    depth: 0.02
  particles:
    size_distribution:
      type: uniform
      units: mm
      min: 2.5
      max: 3.5
    scale_tolerance: 2
  gravity: moon
  seed: 1
  threads: 1
  time_step_safety: 0.2
  pluviation:
    drop_height: 0.05
    deposition_rate: 400
    layer_thickness: 0
    layer_volume_fraction: 0.25
    overfill: 1.15
  settling:
    kinetic_energy_per_grain: 1.0e-10
    min_time: 0.02
    max_time: 0.3
  compaction:
    enabled: false
    target_bulk_density: 0
    target_pressure: 0
    speed: 0.02
    max_time: 2
  levelling:
    enabled: true
  recycling:
    enabled: false
    window_length: 0
    behind: 0
  height_map_resolution: 0
stats:
  particles: 2881
  inserted: 3873
  porosity: 0.48276822125076546
  core_porosity: 0.45499212297818126
  bulk_density: 1499.97215837278
  surface_mean: 0.01877928150075299
  surface_std: 0.00192459197409864
  surface_min: 0.008286910131573677
  surface_max: 0.021241815760731697
  grain_volume: 3.8852964697068255e-05
  time_step: 1.1397503831017935e-05
  preparation_seconds: 426.552884271
  simulated_seconds: 0.2815411396338532
  warnings:
    []
