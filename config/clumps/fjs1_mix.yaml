# Seed 000's four FJS-1 shape classes (sphere-like, elongated, flat, general; world/clump_shapes.hpp
# classifies a CT bounding box a <= b <= c into them) mixed by number. The paper gives the classes'
# shares only in a picture (its Figure 3 and the size distribution of its Figure 7), so the classes
# are mixed in equal numbers here; each class is scaled to the run's equivalent diameter d50.
# The templates' bounding boxes are illustrative aspect ratios (each file says which).
name: fjs1_mix
classes:
  - template: fjs1_sphere_like.yaml   # 4 spheres, box 1 x 1 x 1
    fraction: 0.25
  - template: fjs1_elongated.yaml     # 3 spheres, box 0.5 x 0.5 x 1
    fraction: 0.25
  - template: fjs1_flat.yaml          # 9 spheres, box 0.5 x 1 x 1
    fraction: 0.25
  - template: fjs1_general.yaml       # 4 spheres, box 0.5 x 0.75 x 1
    fraction: 0.25
