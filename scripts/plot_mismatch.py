#!/usr/bin/python3
"""Plots of a mismatch report folder (regolith_explain --out DIR):

  curves.png      measured and simulated (baseline, with the winner) curves per recording: q and
                  volumetric strain against axial strain (triaxial), the pile's surface height
                  against radius (angle of repose)
  residuals.png   residual z (noise units) of every observable against the recordings' primary
                  condition (confining stress, gravity), before / after
  signatures.png  the baseline residual pattern and each screened candidate's signature, item by item

usage: plot_mismatch.py DIR
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def plot_curves(d, rows):
    recs = []
    for r in rows:
        if r["recording"] not in recs:
            recs.append(r["recording"])
    if not recs:
        return
    aor = "radius_m" in rows[0]
    nrow = 1 if aor else 2
    fig, axes = plt.subplots(nrow, len(recs), figsize=(3.2 * len(recs), 3.2 * nrow), squeeze=False)
    style = {"measured": ("k", "-", "measured"), "before": ("tab:red", "--", "baseline"), "after": ("tab:blue", "-", "with winner")}
    for j, rec in enumerate(recs):
        for which, (c, ls, label) in style.items():
            pts = [r for r in rows if r["recording"] == rec and r["which"] == which]
            if not pts:
                continue
            if aor:
                axes[0][j].plot([1e3 * num(p["radius_m"]) for p in pts], [1e3 * num(p["height_m"]) for p in pts],
                                color=c, ls=ls, label=label)
                continue
            e = [100 * num(p["axial_strain"]) for p in pts]
            axes[0][j].plot(e, [num(p["deviatoric_stress_pa"]) / 1e3 for p in pts], color=c, ls=ls, label=label)
            axes[1][j].plot(e, [100 * num(p["volumetric_strain"]) for p in pts], color=c, ls=ls, label=label)
        first = next(r for r in rows if r["recording"] == rec)
        if aor:
            axes[0][j].set_title("%s (%.3g m/s$^2$)" % (rec, num(first["gravity_m_s2"])), fontsize=9)
            axes[0][j].set_xlabel("radius (mm)")
            axes[0][j].set_aspect("equal", adjustable="datalim")
        else:
            axes[0][j].set_title("%s (%.3g kPa)" % (rec, num(first["confining_stress_pa"]) / 1e3), fontsize=9)
            axes[1][j].set_xlabel("axial strain (%)")
    if aor:
        axes[0][0].set_ylabel("surface height (mm)")
    else:
        axes[0][0].set_ylabel("q (kPa)")
        axes[1][0].set_ylabel("volumetric strain (%)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "curves.png"), dpi=110)
    plt.close(fig)


def plot_residuals(d, rows):
    obs = []
    for r in rows:
        if r["observable"] not in obs:
            obs.append(r["observable"])
    if not obs:
        return
    # the primary condition is the column after "part": confining_stress_pa or gravity_m_s2
    cond = list(rows[0].keys())[3]
    scale, label = (1e-3, "confining stress (kPa)") if cond == "confining_stress_pa" else (1.0, cond.replace("_m_s2", " (m/s$^2$)").replace("_", " "))
    fig, axes = plt.subplots(1, len(obs), figsize=(3.2 * max(len(obs), 1.5), 3.2), squeeze=False)
    for i, o in enumerate(obs):
        pts = [r for r in rows if r["observable"] == o]
        x = [num(p[cond]) * scale for p in pts]
        ax = axes[0][i]
        ax.axhspan(-2, 2, color="0.9")
        joined = len(set(x)) == len(x)  # one recording per condition: join them; else markers only
        ax.plot(x, [num(p["z_before"]) for p in pts], "o--" if joined else "o", color="tab:red", label="baseline")
        za = [num(p["z_after"]) for p in pts]
        if any(not math.isnan(v) for v in za):
            ax.plot(x, za, "s-" if joined else "s", color="tab:blue", label="with winner")
        ax.set_xscale("log")
        ax.set_title(o, fontsize=8)
        ax.set_xlabel(label)
    axes[0][0].set_ylabel("z = (measured - simulated) / noise")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "residuals.png"), dpi=110)
    plt.close(fig)


def plot_signatures(d, rows):
    if not rows:
        return
    names = [k for k in rows[0].keys() if k not in ("recording", "observable")]
    labels = ["%s\n%s" % (r["recording"], r["observable"].replace("_pa", "").replace("_", " ")) for r in rows]
    fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(rows)), 4))
    w = 0.8 / max(1, len(names))
    for k, n in enumerate(names):
        ax.bar([i + k * w for i in range(len(rows))], [num(r[n]) for r in rows], w,
               label="baseline residual" if n == "baseline_z" else n, color="k" if n == "baseline_z" else None)
    ax.set_xticks([i + 0.4 for i in range(len(rows))])
    ax.set_xticklabels(labels, rotation=90, fontsize=6)
    ax.set_ylabel("noise units")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "signatures.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    plot_curves(d, read(os.path.join(d, "curves.csv")))
    plot_residuals(d, read(os.path.join(d, "residuals.csv")))
    plot_signatures(d, read(os.path.join(d, "signatures.csv")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
