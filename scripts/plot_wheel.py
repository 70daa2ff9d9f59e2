#!/usr/bin/python3
"""Slip sweeps of the single-wheel rig (regolith_wheel --sweep): steady sinkage and drawbar pull
coefficient DP/W against slip, with error bars of one standard deviation over the steady window,
beside the Wong-Reece prediction (wong_reece.csv) when a sweep folder holds one.

    scripts/plot_wheel.py --out bench/results/wheel/slip_sweep.png \
        bench/results/wheel/earth:"1 g" bench/results/wheel/moon:"1/6 g"
"""
import argparse
import glob
import os
import sys

import yaml


def load_sweep(folder):
    runs = []
    for path in sorted(glob.glob(os.path.join(folder, "slip_*.yaml"))):
        with open(path) as f:
            r = yaml.safe_load(f)
        if not r.get("ok", False):
            print(f"{path}: not steady ({r.get('failure', '')}), left out", file=sys.stderr)
            continue
        runs.append(r)
    runs.sort(key=lambda r: r["set_slip"])
    wr = None
    wr_path = os.path.join(folder, "wong_reece.csv")
    if os.path.exists(wr_path):
        import csv
        with open(wr_path) as f:
            wr = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    return runs, wr


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweeps", nargs="+", help="folder[:label] of a regolith_wheel --sweep run")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--table", help="also write a Markdown table of the steady values here")
    args = ap.parse_args()
    if args.table:
        rows = ["| gravity | slip (set) | slip (measured) | sinkage (mm) | DP (N) | DP/W | torque (N m) | load (N), set | contacts | entry / exit (deg) | Wong-Reece sinkage (mm), DP/W |",
                "|---|---|---|---|---|---|---|---|---|---|---|"]
        for spec in args.sweeps:
            folder, _, label = spec.partition(":")
            runs, wr = load_sweep(folder)
            for r in runs:
                w = r["normal_load_set_n"]
                pred = ""
                if wr:
                    near = min(wr, key=lambda p: abs(p["slip"] - r["set_slip"]))
                    if abs(near["slip"] - r["set_slip"]) < 1e-9:
                        pred = f"{1e3 * near['sinkage_m']:.2f}, {near['pull_coefficient']:.3f}"
                rows.append(
                    f"| {label or folder} | {r['set_slip']:.2f} | {r['slip']['mean']:.3f} | "
                    f"{1e3 * r['sinkage_m']['mean']:.2f} ± {1e3 * r['sinkage_m']['std']:.2f} | "
                    f"{r['drawbar_pull_n']['mean']:.3f} ± {r['drawbar_pull_n']['std']:.3f} | "
                    f"{r['drawbar_pull_n']['mean'] / w:.3f} ± {r['drawbar_pull_n']['std'] / w:.3f} | "
                    f"{r['driving_torque_nm']['mean']:.4f} ± {r['driving_torque_nm']['std']:.4f} | "
                    f"{r['normal_load_n']['mean']:.3f}, {w:.3f} | {r['contacts']['mean']:.1f} | "
                    f"{r['entry_angle_rad']['mean'] * 57.29578:.1f} / {r['exit_angle_rad']['mean'] * 57.29578:.1f} | {pred} |")
        with open(args.table, "w") as f:
            f.write("\n".join(rows) + "\n")
        print(f"wrote {args.table}")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_z, ax_dp) = plt.subplots(1, 2, figsize=(11, 4.2))
    colours = ["C0", "C3", "C2", "C1", "C4"]
    for i, spec in enumerate(args.sweeps):
        folder, _, label = spec.partition(":")
        label = label or os.path.basename(folder.rstrip("/"))
        runs, wr = load_sweep(folder)
        c = colours[i % len(colours)]
        if runs:
            s = [r["slip"]["mean"] for r in runs]
            w = [r["normal_load_set_n"] for r in runs]
            z = [1e3 * r["sinkage_m"]["mean"] for r in runs]
            ze = [1e3 * r["sinkage_m"]["std"] for r in runs]
            dp = [r["drawbar_pull_n"]["mean"] / wi for r, wi in zip(runs, w)]
            dpe = [r["drawbar_pull_n"]["std"] / wi for r, wi in zip(runs, w)]
            ax_z.errorbar(s, z, yerr=ze, fmt="o-", color=c, capsize=3, label=f"DEM {label}")
            ax_dp.errorbar(s, dp, yerr=dpe, fmt="o-", color=c, capsize=3, label=f"DEM {label}")
        if wr:
            ax_z.plot([p["slip"] for p in wr], [1e3 * p["sinkage_m"] for p in wr], "--", color=c,
                      label=f"Wong-Reece {label}")
            ax_dp.plot([p["slip"] for p in wr], [p["pull_coefficient"] for p in wr], "--", color=c,
                       label=f"Wong-Reece {label}")
    ax_z.set_xlabel("slip")
    ax_z.set_ylabel("sinkage (mm)")
    ax_z.set_title("slip-sinkage")
    ax_dp.set_xlabel("slip")
    ax_dp.set_ylabel("drawbar pull coefficient DP/W")
    ax_dp.axhline(0, color="0.7", lw=0.8)
    ax_dp.set_title("drawbar pull")
    for ax in (ax_z, ax_dp):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
