#!/usr/bin/python3
"""Seed 000's numbers beside this engine's runs of the paper's model (bench/seed000/run.sh OUT;
REMEASURE=<built remeasure.cpp> to measure every pile again with half-d50 bins):
reads OUT/grid/runs.csv (the friction x rolling-friction factorial) and OUT/gravity_seed*/runs.csv
(the best point at 1 g and 1/6 g) and prints Markdown tables: the grid against the paper's
regression (its equation 2), our own regression of the same form, the friction that gives the
measured 40.9 deg at the paper's rolling friction, and the gravity effect."""
import csv, glob, math, os, subprocess, sys

PAPER_EQ2 = (103.0, 25.4762, 0.2619)  # AoR = a mu1 + b mu2 + c (deg)
PAPER_BEST = (0.4, 0.01, 41.1)        # the grid point closest to the experiment, and its angle
MEASURED = (40.9, 1.17)               # FJS-1, five experiments (deg)


REMEASURE = os.environ.get("REMEASURE", "")  # bench/seed000/remeasure.cpp, built (see its header)
D50 = 1.0e-3


def read(path):
    """A batch's runs.csv; with $REMEASURE, each ok run's final pile measured again with half-d50
    radial bins (remeasure's angle, std, sides), as remeasured_* keys."""
    if not os.path.exists(path):
        return []
    rows = [r for r in csv.DictReader(open(path))]
    for r in rows:
        frame = os.path.join(os.path.dirname(path), "run_%s" % r["run"], "vtk", "particles_000000.vtp")
        if REMEASURE and r["ok"] == "1" and os.path.exists(frame):
            out = subprocess.run([REMEASURE, frame, str(D50), "0.5", "2", "5"], capture_output=True, text=True)
            if out.returncode == 0:
                a, sd, n = out.stdout.split()[:3]
                r["remeasured_deg"], r["remeasured_std_deg"], r["remeasured_sides"] = float(a), float(sd), int(n)
    return rows


def angle(r):
    """The angle used below: the half-d50 measurement where there is one, else the run's."""
    return r.get("remeasured_deg", float(r["angle_deg"]))


def eq2(mu1, mu2):
    a, b, c = PAPER_EQ2
    return a * mu1 + b * mu2 + c


def fit_plane(pts):
    """Least squares angle = a mu1 + b mu2 + c; returns (a, b, c, R^2)."""
    n = len(pts)
    s = [[0.0] * 3 for _ in range(3)]
    t = [0.0] * 3
    for m1, m2, y in pts:
        x = (m1, m2, 1.0)
        for i in range(3):
            t[i] += x[i] * y
            for j in range(3):
                s[i][j] += x[i] * x[j]
    # Gaussian elimination on the 3 x 3 normal equations
    for i in range(3):
        p = max(range(i, 3), key=lambda r: abs(s[r][i]))
        s[i], s[p], t[i], t[p] = s[p], s[i], t[p], t[i]
        for r in range(i + 1, 3):
            f = s[r][i] / s[i][i]
            for c in range(i, 3):
                s[r][c] -= f * s[i][c]
            t[r] -= f * t[i]
    x = [0.0] * 3
    for i in (2, 1, 0):
        x[i] = (t[i] - sum(s[i][j] * x[j] for j in range(i + 1, 3))) / s[i][i]
    mean = sum(p[2] for p in pts) / n
    ss = sum((p[2] - mean) ** 2 for p in pts)
    res = sum((p[2] - (x[0] * p[0] + x[1] * p[1] + x[2])) ** 2 for p in pts)
    return x[0], x[1], x[2], 1 - res / ss if ss > 0 else float("nan")


def main(out):
    grid = read(os.path.join(out, "grid", "runs.csv"))
    if not grid:  # the grid's points run as parts (run.sh subset, grid_rest)
        for part in ("subset_friction", "subset_rolling", "grid_rest_friction", "grid_rest_rolling", "grid_rest_corners"):
            grid += read(os.path.join(out, part, "runs.csv"))
        grid.sort(key=lambda r: (float(r["friction"]), float(r["rolling_friction"])))
    print("# Seed 000 (FJS-1): the paper's numbers beside this engine's runs of its model\n")
    if grid:
        print("## The friction x rolling-friction grid at 1 g (the points run)\n")
        print("| static friction mu1 | rolling friction mu2 | ours, the run's 1 d50 bins (deg; sides) | ours, half-d50 bins (deg +- section std; sides) | paper's eq. (2) (deg) | ours - eq. (2) | wall (min, beside other jobs) | status |")
        print("|---|---|---|---|---|---|---|---|")
        pts = []
        for r in grid:
            m1, m2 = float(r["friction"]), float(r["rolling_friction"])
            ok = r["ok"] == "1"
            a = angle(r) if ok else float("nan")
            if ok:
                pts.append((m1, m2, a))
            status = "ok" if ok else (r.get("error") or "failed")[:80]
            re = ("%.1f +- %.1f; %d" % (r["remeasured_deg"], r["remeasured_std_deg"], r["remeasured_sides"])
                  if "remeasured_deg" in r else "-")
            print("| %.2f | %.2f | %s | %s | %.1f | %s | %.1f | %s |" % (
                m1, m2, "%.1f" % float(r["angle_deg"]) if ok else "-", re, eq2(m1, m2),
                "%+.1f" % (a - eq2(m1, m2)) if ok else "-", float(r["wall_time_s"]) / 60, status))
        best = [p for p in pts if abs(p[0] - PAPER_BEST[0]) < 1e-9 and abs(p[1] - PAPER_BEST[1]) < 1e-9]
        if best:
            print("\nAt the paper's best point (%.1f, %.2f): ours %.1f deg, the paper's %.1f deg, the experiment %.1f +- %.2f deg."
                  % (PAPER_BEST[0], PAPER_BEST[1], best[0][2], PAPER_BEST[2], MEASURED[0], MEASURED[1]))
        if len(pts) >= 4:
            a, b, c, r2 = fit_plane(pts)
            print("\n## Regression of the same form\n")
            print("| | mu1 coefficient (deg) | mu2 coefficient (deg) | constant (deg) | R^2 |")
            print("|---|---|---|---|---|")
            print("| paper, eq. (2) | %.1f | %.2f | %.2f | not given |" % PAPER_EQ2)
            print("| ours (%d runs) | %.1f | %.2f | %.2f | %.3f |" % (len(pts), a, b, c, r2))
            if a <= 0:
                print("\nOur regression's friction coefficient is not positive: over mu1 = 0.2-0.5 these piles do not"
                      " resolve the static friction, so no friction is calibrated from them (eq. (2) gives mu1 = %.3f"
                      " for %.1f deg at mu2 = %.2f)." % ((MEASURED[0] - PAPER_EQ2[2] - PAPER_EQ2[1] * PAPER_BEST[1])
                                                        / PAPER_EQ2[0], MEASURED[0], PAPER_BEST[1]))
                a = float("nan")
            mu1 = (MEASURED[0] - c - b * PAPER_BEST[1]) / a if a == a else float("nan")
            lo = (MEASURED[0] - MEASURED[1] - c - b * PAPER_BEST[1]) / a if a != 0 else float("nan")
            hi = (MEASURED[0] + MEASURED[1] - c - b * PAPER_BEST[1]) / a if a != 0 else float("nan")
            if a == a:
                print("\nCalibrated (our regression solved for the measured %.1f deg at mu2 = %.2f): mu1 = %.3f"
                  " (%.3f-%.3f for the experiment's +- %.2f deg); the paper's answer is mu1 = 0.4 (eq. (2) gives"
                  " %.3f)." % (MEASURED[0], PAPER_BEST[1], mu1, min(lo, hi), max(lo, hi), MEASURED[1],
                               (MEASURED[0] - PAPER_EQ2[2] - PAPER_EQ2[1] * PAPER_BEST[1]) / PAPER_EQ2[0]))
    best_runs = [("1", r) for r in grid if abs(float(r["friction"]) - PAPER_BEST[0]) < 1e-9
                 and abs(float(r["rolling_friction"]) - PAPER_BEST[1]) < 1e-9 and r["ok"] == "1"]
    for f in sorted(glob.glob(os.path.join(out, "scatter_seed*", "runs.csv"))):
        seed = f.split("scatter_seed")[1].split(os.sep)[0]
        best_runs += [(seed, r) for r in read(f) if r["ok"] == "1"]
    if len(best_runs) > 1:
        v = [angle(r) for _, r in best_runs]
        m = sum(v) / len(v)
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
        print("\n## Packing scatter at the best point (%.1f, %.2f), 1 g\n" % PAPER_BEST[:2])
        print("| packing seed | ours (deg) |")
        print("|---|---|")
        for s_, r in best_runs:
            print("| %s | %.1f |" % (s_, angle(r)))
        print("\nMean %.1f deg, standard deviation %.1f deg over %d piles: a single pile's angle is known to"
              " about that." % (m, sd, len(v)))
    grav = []
    for f in sorted(glob.glob(os.path.join(out, "gravity_seed*", "runs.csv"))):
        seed = f.split("gravity_seed")[1].split(os.sep)[0]
        for r in read(f):
            grav.append((seed, float(r["gravity"]), r["ok"] == "1", angle(r),
                         r.get("remeasured_std_deg", float(r["angle_std_deg"])), float(r["wall_time_s"])))
    if grav:
        print("\n## Gravity at the best point (%.1f, %.2f), 16 mm outlet\n" % PAPER_BEST[:2])
        print("| packing seed | gravity (m/s^2) | ours (deg) | section std (deg) | wall (min) |")
        print("|---|---|---|---|---|")
        for s, g, ok, a, sd, w in grav:
            print("| %s | %.3f | %s | %s | %.1f |" % (s, g, "%.1f" % a if ok else "failed", "%.1f" % sd if ok else "-", w / 60))
        for g in sorted({x[1] for x in grav}, reverse=True):
            v = [x[3] for x in grav if x[1] == g and x[2]]
            if v:
                m = sum(v) / len(v)
                sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
                print("\nAt %.3f m/s^2: mean %.1f deg over %d packings (sd %.1f)." % (g, m, len(v), sd))
        print("\nThe paper (its Figure 10, a picture): the angle is higher at 1/6 g than at 1 g.")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
