# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 8cbf8ff9af062ce1
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: 4abe933a87121431
  threads: 1
  time: 0.5510351177181209
  steps: 48347
description:
  material: config/materials/fjs1_calibrated.yaml
  force: false
  bin:
    length: 0.24
    width: 0.1
    depth: 0.04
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
    deposition_rate: 200
    layer_thickness: 0
    layer_volume_fraction: 0.25
    overfill: 1.15
  settling:
    kinetic_energy_per_grain: 1.0e-10
    min_time: 0.05
    max_time: 2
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
  particles: 36148
  inserted: 46322
  porosity: 0.4550526555107691
  core_porosity: 0.44223425602776356
  bulk_density: 1580.3472990187695
  surface_mean: 0.03882597247773612
  surface_std: 0.0018016029398757586
  surface_min: 0.028603512793779373
  surface_max: 0.04173482209444046
  grain_volume: 0.0005077946543749024
  time_step: 1.1397503831017935e-05
  preparation_seconds: 710.724297482
  simulated_seconds: 0.5510351177181209
  warnings:
    []
