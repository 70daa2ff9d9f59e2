#!/usr/bin/python3
"""Plain long bed against recycled window (bench/recycling_bench.sh OUT): per seed, the steady
means of drawbar pull, driving torque, sinkage and normal load with their block standard errors
(blocks of 0.1 s of samples, longer than the load's correlation at these speeds); then the mean
over seeds of each kind, the window's difference from the plain bed and that difference's
standard error (from the seed-to-seed scatter of both kinds)."""
import csv, glob, math, os, sys
import yaml

QUANTITIES = [("drawbar_pull_n", "drawbar pull (N)", 1.0), ("driving_torque_nm", "driving torque (mN m)", 1e3),
              ("sinkage_m", "sinkage (mm)", 1e3), ("normal_load_n", "normal load (N)", 1.0)]


def block_se(rows, t0, key, block_s=0.1):
    if not rows or key not in rows[0]:  # (a recording keeps no load column)
        return float("nan")
    blocks, cur, start = [], [], None
    for r in rows:
        t = float(r["time_s"])
        if t <= t0 + 1e-12:
            continue
        start = t if start is None else start
        if t - start >= block_s:
            blocks.append(sum(cur) / len(cur))
            cur, start = [], t
        cur.append(float(r[key]))
    if len(blocks) < 3:
        return float("nan")
    m = sum(blocks) / len(blocks)
    return math.sqrt(sum((b - m) ** 2 for b in blocks) / (len(blocks) - 1) / len(blocks))


def mean_sd(v):
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    return m, sd


def main(out):
    runs = {}
    for y in sorted(glob.glob(os.path.join(out, "*_seed*", "slip_*.yaml"))):
        d = os.path.basename(os.path.dirname(y))
        kind, seed = d.split("_seed")
        r = yaml.safe_load(open(y))
        if not r.get("ok"):
            print(f"{d}: failed: {r.get('failure') or r.get('error')}")
            continue
        # the run's full series, else the recording's (what the results folders keep: no load column)
        series = y[:-5] + ".csv"
        if not os.path.exists(series):
            series = os.path.join(os.path.dirname(y), "recording_" + os.path.basename(y)[:-5] + ".csv")
        rows = list(csv.DictReader(open(series)))
        t0 = r["window_s"][0]
        runs.setdefault(kind, {})[int(seed)] = {
            k: (r[k]["mean"], block_se(rows, t0, k)) for k, _, _ in QUANTITIES} | {
            "grains": r["grains"], "wall": r["wall_seconds"], "window": r["window_s"], "travel": r["travel_m"],
            "recycling": r.get("recycling")}
    print("| kind | seed | grains (most held) | " + " | ".join(n for _, n, _ in QUANTITIES) + " | wall (s) |")
    print("|---|---|---|" + "---|" * len(QUANTITIES) + "---|")
    for kind in ("plain", "window"):
        for seed, v in sorted(runs.get(kind, {}).items()):
            held = v["recycling"].get("max_grains") if isinstance(v["recycling"], dict) else None
            cells = [f"{v[k][0] * s:.4g} ± {v[k][1] * s:.2g}" for k, _, s in QUANTITIES]
            print(f"| {kind} | {seed} | {v['grains']}" + (f" ({held})" if held else "") + " | " + " | ".join(cells) +
                  f" | {v['wall']:.0f} |")
    if not runs.get("plain") or not runs.get("window"):
        return
    print()
    print("| quantity | plain, mean ± sd over seeds | window | window - plain | standard error of the difference | verdict (5 %) |")
    print("|---|---|---|---|---|---|")
    for k, name, s in QUANTITIES:
        p = [v[k][0] for v in runs["plain"].values()]
        w = [v[k][0] for v in runs["window"].values()]
        mp, sp = mean_sd(p)
        mw, sw = mean_sd(w)
        se = math.sqrt(sp ** 2 / len(p) + sw ** 2 / len(w))
        rel = (mw - mp) / abs(mp) if mp else float("nan")
        lim = 0.05 * abs(mp)
        if abs(mw - mp) + 2 * se < lim:
            verdict = "within 5 % (two standard errors inside)"
        elif abs(mw - mp) - 2 * se > lim:
            verdict = "differs by more than 5 %"
        else:
            verdict = "not resolved at 5 % by these seeds"
        print(f"| {name} | {mp * s:.4g} ± {sp * s:.2g} | {mw * s:.4g} ± {sw * s:.2g} | {(mw - mp) * s:+.3g} ({100 * rel:+.1f} %) "
              f"| {se * s:.2g} ({100 * se / abs(mp):.1f} %) | {verdict} |")


if __name__ == "__main__":
    main(sys.argv[1])
