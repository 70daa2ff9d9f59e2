# FJS-1 particle model, seed 000 shape class 'sphere_like' (regolith clump_shapes, make_shape_model).
# Bounding box a x b x c = 1 x 1 x 1 mm (illustrative aspect ratios: replace with the CT
# averages), 4 equal spheres of diameter 0.637349 mm in a 2 x 2 staggered layer, inscribed in
# the box, packing density (union / box volume) 0.5000 for the target 0.5.
# Scale with ClumpTemplate::scaled(d / equivalent_diameter()) to a sampled particle size.
# Multi-sphere clump template (regolith). Spheres [x, y, z, radius] in metres, in the body
# frame (origin at the centre of mass, axes along the principal axes of inertia).
# Derived on load, listed for reference:
#   volume 4.99997876e-10 m^3 (union), equivalent diameter 0.000984743628 m
#   principal moments per unit density 5.63687305e-17 5.63687305e-17 5.63687309e-17 m^5 (integrated)
name: fjs1_sphere_like
units: m
spheres:
  - [-0.00018132558179140911, -0.00018132558156172573, 0.00018132558133204229, 0.00031867441843827428]
  - [0.00018132558133204229, 0.00018132558156172573, 0.00018132558179140911, 0.00031867441843827428]
  - [-0.00018132558133204229, 0.00018132558156172573, -0.00018132558179140911, 0.00031867441843827428]
  - [0.00018132558179140911, -0.00018132558156172573, -0.00018132558133204229, 0.00031867441843827428]
