# Plate-sinkage (bevameter) test on a soil bin (regolith_terramechanics plate, run_plate_sinkage;
# protocols/plate_sinkage.hpp). SI units. Every key is optional: a missing key takes the default
# shown here (the built-in PlateSinkageConfig() defaults are the same values); an unknown key is an
# error naming it.
#
# Each plate (one per width) is a closed prism of the bin's wall material pressed down at
# push.speed into the bed as prepared (the bed is reset before each push); pressure = vertical
# load / base area, sinkage from the initial surface under the plate. Bekker's
# p = (k_c / b + k_phi) z^n is fitted over all plates: b is the plate RADIUS of a circle (Bekker's
# and Wong's convention) or the smaller side of a rectangle.

plate:
  shape: circle             # circle | square | rectangle. Default circle
  widths: [0.03, 0.045]     # m, diameter of a circle or smaller side; one push each, two or more sizes
                            # for the Bekker fit; each at least one width from the bin walls. Default [0.03, 0.045]
  length_ratio: 2.0         # -, rectangle only: longer side / width, >= 1. Default 2
  segments: 48              # -, circle: sides of the polygon (its area is the circle's), 8..720. Default 48
  offset_x: 0.0             # m, plate centre from the bin centre along x. Default 0
  offset_y: 0.0             # m, along y. Default 0

push:
  speed: 0.01               # m/s, plate speed downward; quasi-static when the inertial number
                            # (v / b) d50 sqrt(rho_s / p) stays below max_inertial_number. Default 0.01
  max_sinkage: 0.02         # m, the push ends this far below the initial surface. Default 0.02
  start_gap: 0.5            # d50, base above the highest grain under the plate at the start. Default 0.5
  output_interval: 2.5e-4   # m of plate travel per curve point (loads averaged over it). Default 2.5e-4
  max_inertial_number: 0.01 # -, the result warns beyond it. Default 0.01

fit:                        # Bekker fit (protocols/bekker_fit.hpp)
  z_min: 0.0                # m, points with smaller sinkage are left out of the fit. Default 0
  z_max: 0.0                # m, points with larger sinkage are left out; 0 = none. Default 0
  n_min: 0.02               # -, search range of the exponent n. Default 0.02
  n_max: 4.0                # -. Default 4

run:
  progress_interval: 0.02   # s of simulated time between progress lines. Default 0.02
  output_dir: ""            # empty: no files (the tool sets it with --out). Default ""
