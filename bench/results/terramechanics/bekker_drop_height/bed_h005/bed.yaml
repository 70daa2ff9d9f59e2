# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: config/materials/fjs1_calibrated.yaml
  relative_to: package
  hash: 8cbf8ff9af062ce1
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: 91c5febd605517ee
  threads: 1
  time: 0.42953772687940145
  steps: 37687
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
    drop_height: 0.05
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
  particles: 45098
  inserted: 56714
  porosity: 0.44357947506210815
  core_porosity: 0.4298919502206944
  bulk_density: 1613.6195223198863
  surface_mean: 0.058772065862675985
  surface_std: 0.0019276387495080895
  surface_min: 0.030023181810975075
  surface_max: 0.06163349002599716
  grain_volume: 0.0006409588812842928
  time_step: 1.1397503831017935e-05
  preparation_seconds: 216.453744079
  simulated_seconds: 0.42953772687940145
  warnings:
    []
