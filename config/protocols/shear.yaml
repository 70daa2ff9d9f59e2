# Direct shear test on a soil bin (regolith_terramechanics shear, run_shear_test;
# protocols/shear_test.hpp). SI units. Every key is optional: a missing key takes the default shown
# here (the built-in ShearTestConfig() defaults are the same values); an unknown key is an error
# naming it.
#
# A square box is cut out of the prepared bed (the grains not wholly inside its footprint are
# removed): a lower box fixed from the floor to the shear plane, an upper ring moved along +x, both
# with a flange at the shear plane; a top plate under a proportional-integral normal-stress servo.
# One test per normal stress on the bed as prepared (reset before each). Outputs: tau vs
# displacement, Mohr-Coulomb c, phi of the peaks (and of the residuals), Janosi's K.

box:
  side: 0.0                 # m, inside of the square box; 0 = 0.8 x the smaller bin side. Default 0
  shear_depth: 0.0          # m, shear plane below the initial mean surface of the sample; 0 = half the
                            # sample height. At least two largest grains each side. Default 0
  flange: 0.0               # m, flange width; 0 = max displacement + 2 largest grain diameters. Default 0
  ring_height: 3.0          # largest grain diameters, upper ring's top above the highest grain. Default 3

normal:
  stresses: [5000, 10000, 20000]  # Pa, one test each (three or more for c and phi). Default [5000, 10000, 20000]
  servo_gain: 0.01          # m/s of top-plate speed per unit relative stress error (proportional). Default 0.01
  servo_integral_time: 0.01 # s, integral time (keeps the stress on target while the sample dilates). Default 0.01
  servo_max_speed: 0.05     # m/s, fastest top-plate motion. Default 0.05
  servo_filter_time: 2.0e-4 # s, time constant of the low-pass filter on the plate stress. Default 2e-4
  tolerance: 0.03           # -, relative: consolidation ends once the stress stays within it. Default 0.03
  consolidation_time: 0.03  # s, consolidate at least this long. Default 0.03
  max_consolidation_time: 0.5  # s, then shear anyway with a warning. Default 0.5

shear:
  speed: 0.01               # m/s of the upper ring; quasi-static when (v / 10 d50) d50 sqrt(rho_s / sigma)
                            # stays below max_inertial_number. Default 0.01
  max_displacement: 0.0     # m; 0 = 0.1 x box side (a laboratory box's 10 %). Default 0
  output_interval: 1.0e-4   # m of displacement per curve point (loads averaged over it). Default 1e-4
  residual_window: 0.2      # -, residual = mean stress over this last fraction of the displacement. Default 0.2
  area_correction: true     # true: stresses over the overlap side x (side - displacement); false: side^2. Default true
  max_inertial_number: 0.01 # -, the result warns beyond it. Default 0.01

fit:
  janosi_up_to_peak: true   # true: Janosi's K from each curve up to its peak (the exponential has no peak). Default true

run:
  progress_interval: 0.02   # s of simulated time between progress lines. Default 0.02
  output_dir: ""            # empty: no files (the tool sets it with --out). Default ""
