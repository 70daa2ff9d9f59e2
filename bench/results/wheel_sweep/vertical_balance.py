#!/usr/bin/python3
# The rig's vertical force balance over each steady window of the slip sweep (run from the package
# root): the DEM load plus the vertical joint's damper (20 N s/m times the wheel's sinking speed,
# the slope of the samples' z) against the set load.
import csv, glob, os, yaml, sys
# vertical balance over the steady window: W_set = F_dem + c * (-dz/dt) + m a  (damper c = 20 N s/m)
c = 20.0
for g in sys.argv[1:] or ("earth", "moon", "moon_long"):
    for y in sorted(glob.glob(f"bench/results/wheel_sweep/{g}/slip_*.yaml")):
        r = yaml.safe_load(open(y))
        t0, t1 = r["window_s"]
        rows = [row for row in csv.DictReader(open(y[:-5] + ".csv")) if float(row["time_s"]) > t0 + 1e-12]
        t = [float(x["time_s"]) for x in rows]; z = [float(x["z_m"]) for x in rows]
        n = len(t); mt = sum(t) / n; mz = sum(z) / n
        slope = sum((a - mt) * (b - mz) for a, b in zip(t, z)) / sum((a - mt) ** 2 for a in t)
        W = r["normal_load_set_n"]; F = r["normal_load_n"]["mean"]
        print(f"{g} slip {r['set_slip']:.1f}: DEM {F:.3f} N of {W:.3f} N ({100*(F/W-1):+.1f} %); wheel sinking at {-1000*slope:.2f} mm/s -> damper {c*-slope:.3f} N; DEM + damper {100*((F + c*-slope)/W-1):+.1f} %")
