# A triaxial test small enough for campaign tests (a few hundred spheres, 0.5 % axial strain:
# about one CPU second): its numbers mean nothing physically, its bits are what is compared.
sample:
  height: 0.06
  diameter: 0.04
  d_min: 0.005
  d_max: 0.007
  porosity: 0.44
preparation:
  max_phase_time: 0.1
shear:
  max_axial_strain: 0.005
  output_strain_interval: 0.001
  residual_strain_window: 0.002
run:
  seed: 1
  threads: 1
