# FJS-1 particle model, seed 000 shape class 'flat' (regolith clump_shapes, make_shape_model).
# Bounding box a x b x c = 0.5 x 1 x 1 mm (illustrative aspect ratios: replace with the CT
# averages), 9 equal spheres of diameter 0.379439 mm in a 3 x 3 staggered layer, inscribed in
# the box, packing density (union / box volume) 0.5000 for the target 0.5.
# Scale with ClumpTemplate::scaled(d / equivalent_diameter()) to a sampled particle size.
# Multi-sphere clump template (regolith). Spheres [x, y, z, radius] in metres, in the body
# frame (origin at the centre of mass, axes along the principal axes of inertia).
# Derived on load, listed for reference:
#   volume 2.5e-10 m^3 (union), equivalent diameter 0.000781592642 m
#   principal moments per unit density 2.08094505e-17 2.08094505e-17 3.60836171e-17 m^5 (exact)
name: fjs1_flat
units: m
spheres:
  - [-0.00039044733648139064, -0.00020024650556703339, -5.3383328265275938e-05, 0.00018971965454026886]
  - [-9.5100415457178636e-05, -0.00029534692102421202, 6.7177362654186355e-05, 0.00018971965454026886]
  - [0.00020024650556703339, -0.00039044733648139064, -5.3383328265275938e-05, 0.00018971965454026886]
  - [-0.00029534692102421202, 9.5100415457178636e-05, 6.7177362654186355e-05, 0.00018971965454026886]
  - [0, 0, -5.3383328265275938e-05, 0.00018971965454026886]
  - [0.00029534692102421202, -9.5100415457178636e-05, 6.7177362654186355e-05, 0.00018971965454026886]
  - [-0.00020024650556703339, 0.00039044733648139064, -5.3383328265275938e-05, 0.00018971965454026886]
  - [9.5100415457178636e-05, 0.00029534692102421202, 6.7177362654186355e-05, 0.00018971965454026886]
  - [0.00039044733648139064, 0.00020024650556703339, -5.3383328265275938e-05, 0.00018971965454026886]
