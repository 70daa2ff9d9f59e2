# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 8cbf8ff9af062ce1
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: fceef409ed82174c
  threads: 1
  time: 0.5846463565159066
  steps: 51296
description:
  material: config/materials/fjs1_calibrated.yaml
  force: false
  bin:
    length: 0.14
    width: 0.14
    depth: 0.06
  particles:
    size_distribution:
      type: uniform
      units: mm
      min: 2.5
      max: 3.5
    scale_tolerance: 2
  gravity: earth
  seed: 1
  threads: 1
  time_step_safety: 0.2
  pluviation:
    drop_height: 0
    deposition_rate: 400
    layer_thickness: 0
    layer_volume_fraction: 0.25
    overfill: 1.15
  settling:
    kinetic_energy_per_grain: 1.0e-10
    min_time: 0.05
    max_time: 1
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
    slab: 0
    behind: 0
  height_map_resolution: 0
stats:
  particles: 45544
  inserted: 56714
  porosity: 0.43861773009678207
  core_porosity: 0.42445445806602067
  bulk_density: 1628.0085827193318
  surface_mean: 0.05888786665241931
  surface_std: 0.001726455808201332
  surface_min: 0.04740960896015167
  surface_max: 0.061658985912799835
  grain_volume: 0.0006479486433214262
  time_step: 1.1397503831017935e-05
  preparation_seconds: 398.711009626
  simulated_seconds: 0.5846463565159066
  warnings:
    []
