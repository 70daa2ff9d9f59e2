# A soil bed of regolith (terrain/bed.hpp): Bed::load reads this file and the checkpoint it names.
format: regolith-bed 1
material:
  file: bench/results/terramechanics/bekker_rolling01/fjs1_rolling01.yaml
  relative_to: absolute
  hash: 64f36efa17e3f430
  hash_kind: fnv1a64 of the file's bytes
checkpoint:
  file: bed.ckpt
  hash: 54e4815caad239a7
  threads: 1
  time: 0.7539790709339135
  steps: 66153
description:
  material: bench/results/terramechanics/bekker_rolling01/fjs1_rolling01.yaml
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
  particles: 47489
  inserted: 56714
  porosity: 0.414641417794931
  core_porosity: 0.4008207314320885
  bulk_density: 1697.5398883947
  surface_mean: 0.05897544604005615
  surface_std: 0.0016938367304659926
  surface_min: 0.04374251142144203
  surface_max: 0.061689745634794235
  grain_volume: 0.0006766269561868088
  time_step: 1.1397503831017935e-05
  preparation_seconds: 618.76807306
  simulated_seconds: 0.7539790709339135
  warnings:
    []
