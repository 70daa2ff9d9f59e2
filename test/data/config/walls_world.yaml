# One wall of every type (test/unit/test_config.cpp).
materials: [{name: grain}, {name: steel, youngs_modulus: 200.0e9}]
walls:
  - {type: plane, material: steel, point: [0, 0, -0.01], normal: [0, 0, 2], extent: 0.05,
     motion: {velocity: [0, 0, 0.01], angular_velocity: [0, 0, 1], origin: [0, 0, -0.01]}}
  - {type: cylinder, name: drum, axis_point: [0, 0, 0], axis: [0, 1, 0], radius: 0.02, inside: true,
     z0: -0.01, z1: 0.01, motion: {radial_velocity: -0.001}}
  - {type: cone, name: funnel, axis_point: [0, 0, 0.02], z_bottom: 0, r_bottom: 0.003, z_top: 0.01, r_top: 0.01,
     enabled: false}
  - {type: mesh, name: rock, material: steel, file: tetra.obj, scale: 0.01, translation: [0.05, 0, 0]}
particles:
  - {count: 20, region: {shape: box, min: [-0.005, -0.005, 0], max: [0.005, 0.005, 0.01]},
     size: {type: monodisperse, diameter: 0.001}}
