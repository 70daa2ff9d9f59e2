# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 7e3cf0540a6532e2
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: ad843a70f3a2a9c9
  threads: 1
  time: 0.31924408230680457
  steps: 28010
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
  gravity: earth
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
  particles: 2956
  inserted: 4366
  porosity: 0.4676087770495021
  core_porosity: 0.43371634834004436
  bulk_density: 1543.9345465564438
  surface_mean: 0.01883638601984594
  surface_std: 0.0016741498348043522
  surface_min: 0.010413597337901592
  surface_max: 0.021595872938632965
  grain_volume: 4.011330635629377e-05
  time_step: 1.1397503831017935e-05
  preparation_seconds: 823.408903415
  simulated_seconds: 0.31924408230680457
  warnings:
    []
