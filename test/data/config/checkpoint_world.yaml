# Checkpoint / determinism test world (test/unit/test_checkpoint.cpp): a lattice block on a plate
# inside a cylinder with a second block thrown onto it, under a strong gravity, so pair, wall and
# rolling histories are busy within a few hundred steps.
gravity: [0, 0, -200]
threads: 2
seed: 7
materials:
  - name: grain
    density: 2900
    youngs_modulus: 45.0e6
    poisson_ratio: 0.3
  - name: steel
    youngs_modulus: 200.0e9
interactions:
  default: {restitution: 0.3, friction: 0.6, rolling_friction: 0.1}
contact: {normal: hertz, tangential: mindlin_history, rolling: epsd2}
walls:
  - {type: plane, name: plate, material: steel, point: [0, 0, 0], normal: [0, 0, 1], extent: 0.02}
  - {type: cylinder, name: column, material: steel, radius: 0.008, z0: 0, z1: 0.03}
particles:
  - material: grain
    count: 500
    method: lattice
    region: {shape: cylinder, base: [0, 0, 0.0], radius: 0.0075, height: 0.006}
    size: {type: uniform, min: 0.9, max: 1.1, units: mm}
    velocity: [0.2, 0, -0.5]
  - material: grain
    count: 150
    region: {shape: cylinder, base: [0, 0, 0.0062], radius: 0.0075, height: 0.005}
    size: {type: monodisperse, diameter: 1.0, units: mm}
    velocity: [-0.3, 0.1, -1.5]
