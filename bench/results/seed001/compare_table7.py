#!/usr/bin/python3
"""Our simulated angles of seed 001's Table 7 rows against the paper's: scatter plot, Pearson
correlation, mean and largest difference, and the elementary effects of every trajectory step
whose two rows both ran, ours against the paper's (deg per unit coded change).
    compare_table7.py RUNS_CSV OUT_PNG [--markdown]"""
import csv, math, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table7_trajectories import RANGES, effects, load, trajectories  # noqa: E402

NAMES = ["friction", "adhesive distance", "force fraction", "restitution", "rolling resistance",
         "tangential stiffness ratio"]


def main():
    runs_csv, png = sys.argv[1], sys.argv[2]
    md = "--markdown" in sys.argv
    here = os.path.dirname(os.path.abspath(__file__))
    _, table = load(os.path.join(here, "../../../test/data/calibration/seed001_table7.csv"))
    X = [r[:6] for r in table]
    paper = [r[6] for r in table]
    ours = {}
    failed = {}
    with open(runs_csv) as f:
        for r in csv.DictReader(f):
            if r["status"] == "ok" and r["aor_deg"]:
                ours[int(r["row"]) - 1] = float(r["aor_deg"])
            else:
                failed[int(r["row"]) - 1] = r["status"]
    rows = sorted(ours)
    p = [paper[i] for i in rows]
    o = [ours[i] for i in rows]
    n = len(rows)
    d = [b - a for a, b in zip(p, o)]
    mp, mo = sum(p) / n, sum(o) / n
    cov = sum((a - mp) * (b - mo) for a, b in zip(p, o))
    sp = math.sqrt(sum((a - mp) ** 2 for a in p))
    so = math.sqrt(sum((b - mo) ** 2 for b in o))
    r = cov / (sp * so) if sp > 0 and so > 0 else float("nan")
    imax = max(range(n), key=lambda k: abs(d[k]))
    print(f"runs ok {n}, failed {len(failed)}: rows {[i + 1 for i in sorted(failed)]}")
    print(f"paper mean {mp:.2f} deg, ours mean {mo:.2f} deg, mean difference (ours - paper) {sum(d) / n:+.2f} deg, "
          f"mean |difference| {sum(abs(x) for x in d) / n:.2f} deg, largest {d[imax]:+.2f} deg (row {rows[imax] + 1})")
    print(f"Pearson r {r:.3f} over {n} runs")
    if md:
        print("\n| row | f | delta_adh (mm) | f_adh | e | f_r | r_K | paper (deg) | ours (deg) | ours - paper |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for i in sorted(set(ours) | set(failed)):
            x = X[i]
            ov = f"{ours[i]:.2f}" if i in ours else "failed"
            dv = f"{ours[i] - paper[i]:+.2f}" if i in ours else ""
            print(f"| {i + 1} | {x[0]:g} | {x[1] * 1e3:g} | {x[2]:g} | {x[3]:g} | {x[4]:g} | {x[5]:g} | "
                  f"{paper[i]:.2f} | {ov} | {dv} |")
    # Elementary effects of every trajectory step whose two rows both ran.
    if md:
        print("\n| trajectory | step (rows) | factor | coded step | paper EE | ours EE |\n|---|---|---|---|---|---|")
    else:
        print("\nelementary effects (deg per unit coded change) of the steps whose two rows both ran:")
    yo = [ours.get(i, float("nan")) for i in range(len(X))]
    for t, path in enumerate(trajectories(X)):
        for (a, b), (k, dx, ep), (_, _, eo) in zip(zip(path, path[1:]), effects(X, paper, path), effects(X, yo, path)):
            if a in ours and b in ours:
                print(f"| {t} | {a + 1} -> {b + 1} | {NAMES[k]} | {dx:+.1f} | {ep:+.2f} | {eo:+.2f} |" if md else
                      f"  trajectory {t} rows {a + 1}->{b + 1} {NAMES[k]:28s} step {dx:+.1f}: paper {ep:+7.2f}  ours {eo:+7.2f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.2, 5))
    ax.scatter(p, o, c="tab:blue", zorder=3)
    for i, a, b in zip(rows, p, o):
        ax.annotate(str(i + 1), (a, b), textcoords="offset points", xytext=(4, 3), fontsize=8)
    fp = [paper[i] for i in sorted(failed)]
    lo = min(p + o) - 3
    hi = max(p + o + fp) + 3
    if fp:  # failed runs (the funnel clogged): at the paper's angle, on the bottom edge
        ax.scatter(fp, [lo + 0.8] * len(fp), marker="x", c="tab:red", zorder=3,
                   label=f"no angle: funnel clogged ({len(fp)})")
        for i in sorted(failed):
            ax.annotate(str(i + 1), (paper[i], lo + 0.8), textcoords="offset points", xytext=(4, 3), fontsize=8)
    ax.plot([lo, hi], [lo, hi], "k--", lw=1, label="ours = paper")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel("seed 001 Table 7 angle of repose (deg)")
    ax.set_ylabel("regolith_aor angle of repose (deg)")
    ax.set_title(f"Table 7 rows, {n} runs: r = {r:.2f}, mean diff {sum(d) / n:+.1f} deg", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main()
