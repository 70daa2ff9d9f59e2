# FJS-1 particle model, seed 000 shape class 'elongated' (regolith clump_shapes, make_shape_model).
# Bounding box a x b x c = 0.5 x 0.5 x 1 mm (illustrative aspect ratios: replace with the CT
# averages), 3 equal spheres of diameter 0.44813 mm in a 1 x 3 staggered layer, inscribed in
# the box, packing density (union / box volume) 0.5000 for the target 0.5.
# Scale with ClumpTemplate::scaled(d / equivalent_diameter()) to a sampled particle size.
# Multi-sphere clump template (regolith). Spheres [x, y, z, radius] in metres, in the body
# frame (origin at the centre of mass, axes along the principal axes of inertia).
# Derived on load, listed for reference:
#   volume 1.25e-10 m^3 (union), equivalent diameter 0.000620350491 m
#   principal moments per unit density 2.84043004e-18 9.59508866e-18 9.7656806e-18 m^5 (exact)
name: fjs1_elongated
units: m
spheres:
  - [-0.00027593484348003596, -2.2851291122377668e-05, 4.5448464851952742e-20, 0.00022406515651996405]
  - [6.4579370090305935e-21, 5.0503523652602861e-05, -2.3716922523120409e-20, 0.00022406515651996405]
  - [0.00027593484348003596, -2.2851291122377736e-05, -2.5119674117849533e-20, 0.00022406515651996405]
