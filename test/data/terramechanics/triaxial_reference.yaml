# Reference value (computed once, not by the test that reads it): the triaxial protocol's peak
# friction angle of the calibrated FJS-1 material (config/materials/fjs1_calibrated.yaml: Hertz,
# seed001 damping, linear_coulomb friction 0.713, linear_spring_limit rolling 0.652, restitution
# 0.2, E 45 MPa, nu 0.5, 2900 kg/m^3) on 2.5-3.5 mm spheres (the grains of test_shear_test's
# poured bed), 60 x 30 mm cell (1,605 spheres), porosity 0.439 after consolidation, gravity 9.81,
# confining stress 5 kPa, inertial number 2.5e-3, to 6 % axial strain. Made 2026-12-21 by
#   regolith_triaxial --set material.density=2900 --set material.youngs_modulus=4.5e7 \
#     --set material.poisson_ratio=0.5 --set particle_particle.friction=0.71332487142855427 \
#     --set particle_particle.rolling_friction=0.65201915814506373 --set particle_particle.restitution=0.2 \
#     --set contact.damping=seed001 --set contact.rolling=linear_spring_limit --set sample.height=0.06 \
#     --set sample.diameter=0.03 --set sample.d_min=0.0025 --set sample.d_max=0.0035 --set sample.porosity=0.45 \
#     --set confinement.gravity=9.81 --set shear.max_axial_strain=0.06 --set shear.inertial_number=2.5e-3 \
#     --confining 5000 --threads 1 --out DIR --no-plot
# (run as the first of --confining 5000,10000,20000; the other two did not finish in the time
# available on the shared machine). phi = asin((sigma1 - sigma3) / (sigma1 + sigma3)) of that one
# test, c = 0: q = 12.90 kPa at sigma3 = 5 kPa. q was still rising at 6 % strain (residual 12.46
# kPa over the last 2 %), so this is a lower bound of the peak angle, by about a degree.
phi_deg: 34.28
confining_stress_pa: 5000
peak_deviatoric_stress_pa: 12895.3
porosity: 0.4393
kind: lower bound (curve not yet at its peak at 6 % axial strain)
