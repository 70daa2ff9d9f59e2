# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 8cbf8ff9af062ce1
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: d39c2b1027b35c53
  threads: 2
  time: 0.6421353658395295
  steps: 28170
description:
  material: config/materials/fjs1_calibrated.yaml
  force: true
  bin:
    length: 0.7
    width: 0.36
    depth: 0.024
  particles:
    size_distribution:
      type: uniform
      units: mm
      min: 5.0
      max: 6.0
    scale_tolerance: 2
  gravity: moon
  seed: 1
  threads: 2
  time_step_safety: 0.2
  pluviation:
    drop_height: 0.05
    deposition_rate: 300
    layer_thickness: 0
    layer_volume_fraction: 0.25
    overfill: 1.15
  settling:
    kinetic_energy_per_grain: 1.0e-09
    min_time: 0.05
    max_time: 0.4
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
  particles: 36632
  inserted: 60249
  porosity: 0.4670226180483399
  core_porosity: .nan
  bulk_density: 1545.634407659814
  surface_mean: 0.02165245962388475
  surface_std: 0.0033420563869417524
  surface_min: 0.003355349414050579
  surface_max: 0.026799025014042854
  grain_volume: 0.002908148353274334
  time_step: 2.279500766203587e-05
  preparation_seconds: 99.233216638
  simulated_seconds: 0.6421353658395295
  warnings:
    []
