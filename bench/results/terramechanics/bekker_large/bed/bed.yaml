# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 8cbf8ff9af062ce1
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: 7309c67ca8f2a778
  threads: 2
  time: 0.9469616058013627
  steps: 83085
description:
  material: config/materials/fjs1_calibrated.yaml
  force: false
  bin:
    length: 0.2
    width: 0.2
    depth: 0.08
  particles:
    size_distribution:
      type: uniform
      units: mm
      min: 2.5
      max: 3.5
    scale_tolerance: 2
  gravity: earth
  seed: 1
  threads: 2
  time_step_safety: 0.2
  pluviation:
    drop_height: 0.05
    deposition_rate: 200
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
  particles: 124962
  inserted: 154358
  porosity: 0.4340658441630436
  core_porosity: 0.4242687036378956
  bulk_density: 1641.2090519271735
  surface_mean: 0.0789423736289897
  surface_std: 0.0017587911652810822
  surface_min: 0.06640700995922089
  surface_max: 0.08177095651626587
  grain_volume: 0.001787047423179516
  time_step: 1.1397503831017935e-05
  preparation_seconds: 1090.876835266
  simulated_seconds: 0.9469616058013627
  warnings:
    []
