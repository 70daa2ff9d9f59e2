# FJS-1 particle model, seed 000 shape class 'general' (regolith clump_shapes, make_shape_model).
# Bounding box a x b x c = 0.5 x 0.75 x 1 mm (illustrative aspect ratios: replace with the CT
# averages), 4 equal spheres of diameter 0.464243 mm in a 1 x 4 staggered layer, inscribed in
# the box, packing density (union / box volume) 0.5000 for the target 0.5.
# Scale with ClumpTemplate::scaled(d / equivalent_diameter()) to a sampled particle size.
# Multi-sphere clump template (regolith). Spheres [x, y, z, radius] in metres, in the body
# frame (origin at the centre of mass, axes along the principal axes of inertia).
# Derived on load, listed for reference:
#   volume 1.87497736e-10 m^3 (union), equivalent diameter 0.000710121184 m
#   principal moments per unit density 7.22448962e-18 1.36700434e-17 1.65653542e-17 m^5 (integrated)
name: fjs1_general
units: m
spheres:
  - [-0.0003040575611609854, -6.4742487832102194e-06, 4.6584304780008524e-11, 0.00023212136105949278]
  - [-1.4072526161117465e-05, 0.00016884647926126682, -1.988760100718912e-11, 0.00023212136105949278]
  - [1.4072526161117355e-05, -0.0001688464792612668, 1.9887601030906053e-11, 0.00023212136105949278]
  - [0.0003040575611609854, 6.4742487832101923e-06, -4.6584304756291601e-11, 0.00023212136105949278]
