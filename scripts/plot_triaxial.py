#!/usr/bin/python3
"""Plots of regolith_triaxial output.

    plot_triaxial.py DIR

DIR is what `regolith_triaxial --out DIR` wrote: summary.csv, mohr.csv, optional comparison.csv and
one folder per test with curve.csv and particles.csv (or, for a single test, those two in DIR).
Writes into DIR:
  triaxial_curves.png   q - axial strain and volumetric strain - axial strain of every test
                        (measured peaks of comparison.csv as crosses)
  triaxial_mohr.png     Mohr circles at the peaks with the fitted envelope(s) of mohr.csv
  failure_<test>.png    the mid-section (|y| < d) at the end of the test: spheres coloured by their
                        rotation during shear, and by the local shear strain (least-squares
                        displacement gradient over the neighbours within 1.6 d)
Sign conventions as data/recordings/FORMAT.md: compression positive, volumetric strain positive in
contraction.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def columns(rows, *names):
    return [np.array([float(r[n]) for r in rows]) for n in names]


def tests(out):
    """(label, folder) of every test."""
    found = []
    summary = os.path.join(out, "summary.csv")
    if os.path.exists(summary):
        for r in read_csv(summary):
            folder = os.path.join(out, r["dir"]) if r.get("dir") else out
            if not os.path.exists(os.path.join(folder, "curve.csv")):
                folder = out
            label = "s3 = %.2f kPa" % (float(r["confining_stress_pa"]) / 1e3)
            if r.get("label"):
                label += " " + r["label"]
            found.append((label, folder, r))
    elif os.path.exists(os.path.join(out, "curve.csv")):
        found.append(("test", out, None))
    return found


def plot_curves(out, found):
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for label, folder, _ in found:
        path = os.path.join(folder, "curve.csv")
        if not os.path.exists(path):
            continue
        rows = read_csv(path)
        if not rows:
            continue
        ea, q, ev = columns(rows, "axial_strain", "deviatoric_stress_pa", "volumetric_strain")
        (line,) = a1.plot(100 * ea, q / 1e3, label=label)
        a2.plot(100 * ea, 100 * ev, color=line.get_color(), label=label)
    comp = os.path.join(out, "comparison.csv")
    if os.path.exists(comp):
        for r in read_csv(comp):
            try:
                a1.plot(100 * float(r["measured_strain_at_peak"]), float(r["measured_peak_pa"]) / 1e3, "kx", ms=10,
                        mew=2, zorder=5)
            except ValueError:
                pass
        a1.plot([], [], "kx", label="measured peaks (recordings)")
    a1.set_xlabel("axial strain (%)")
    a1.set_ylabel("deviatoric stress q (kPa)")
    a1.grid(alpha=0.3)
    a1.legend(fontsize=7, loc="lower right", framealpha=0.6)
    a2.set_xlabel("axial strain (%)")
    a2.set_ylabel("volumetric strain (%, + contraction)")
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "triaxial_curves.png"), dpi=120)
    plt.close(fig)


def plot_mohr(out, found):
    peaks = []
    for label, folder, r in found:
        if r is None or r.get("ok") == "0":
            continue
        peaks.append((float(r["confining_stress_pa"]), float(r["peak_deviatoric_stress_pa"]), label))
    if not peaks:
        return
    fig, ax = plt.subplots(figsize=(9, 5))
    smax = tmax = 0
    for s3, q, label in peaks:
        tmax = max(tmax, q / 2)
        c, rad = s3 + q / 2, q / 2
        t = np.linspace(0, math.pi, 200)
        ax.plot((c + rad * np.cos(t)) / 1e3, rad * np.sin(t) / 1e3, lw=1, label=label)
        smax = max(smax, s3 + q)
    mohr = os.path.join(out, "mohr.csv")
    if os.path.exists(mohr):
        s = np.linspace(0, smax, 50)
        for r in read_csv(mohr):
            cpa, phi = float(r["c_pa"]), math.radians(float(r["phi_deg"]))
            style = "k--" if r["group"] == "measured" else "r-"
            ax.plot(s / 1e3, (cpa + s * math.tan(phi)) / 1e3, style,
                    label="%s: c = %.2f kPa, phi = %.1f deg" % (r["group"], cpa / 1e3, math.degrees(phi)))
    ax.set_xlim(0, smax / 1e3 * 1.05)
    ax.set_ylim(0, 1.35 * tmax / 1e3)
    ax.set_aspect("equal")
    ax.set_xlabel("normal stress (kPa)")
    ax.set_ylabel("shear stress (kPa)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "triaxial_mohr.png"), dpi=120)
    plt.close(fig)


def local_shear_strain(x0, x, d):
    """Shear strain sqrt(2 e':e') of the best-fit displacement gradient of each sphere's neighbours
    within 1.6 d (initial positions)."""
    try:
        from scipy.spatial import cKDTree

        groups = cKDTree(x0).query_ball_point(x0, 1.6 * d)
    except ImportError:  # brute force in blocks (a few thousand spheres)
        groups = []
        for a in range(0, len(x0), 256):
            d2 = ((x0[a:a + 256, None, :] - x0[None, :, :]) ** 2).sum(-1)
            groups.extend(list(np.nonzero(row < (1.6 * d) ** 2)[0]) for row in d2)
    u = x - x0
    gam = np.zeros(len(x0))
    for i, nb in enumerate(groups):
        nb = [j for j in nb if j != i]
        if len(nb) < 4:
            continue
        dx = x0[nb] - x0[i]
        du = u[nb] - u[i]
        g, *_ = np.linalg.lstsq(dx, du, rcond=None)  # du = dx @ g
        e = 0.5 * (g + g.T)
        dev = e - np.trace(e) / 3 * np.eye(3)
        gam[i] = math.sqrt(2.0 * np.sum(dev * dev))
    return gam


def plot_failure(out, label, folder):
    path = os.path.join(folder, "particles.csv")
    if not os.path.exists(path):
        return
    rows = read_csv(path)
    if not rows:
        return
    r, x0, y0, z0, x, y, z, rot = columns(rows, "radius_m", "x0_m", "y0_m", "z0_m", "x_m", "y_m", "z_m",
                                          "rotation_rad")
    d = 2 * np.mean(r)
    P0 = np.stack([x0, y0, z0], 1)
    P = np.stack([x, y, z], 1)
    gam = local_shear_strain(P0, P, d)
    cut = np.abs(y) < 0.5 * d
    panels = [("rotation during shear (rad)", rot), ("local shear strain", gam)]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 6.5))
    axes = np.atleast_1d(axes)
    for ax, (title, val) in zip(axes, panels):
        circles = [Circle((x[i], z[i]), math.sqrt(max(r[i] ** 2 - y[i] ** 2, 0.25 * r[i] ** 2)))
                   for i in np.nonzero(cut)[0]]
        pc = PatchCollection(circles, cmap="viridis")
        v = val[cut]
        pc.set_array(v)
        pc.set_clim(0, np.percentile(val, 98) if len(val) else 1)
        ax.add_collection(pc)
        ax.set_xlim(x.min() - d, x.max() + d)
        ax.set_ylim(z.min() - d, z.max() + d)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        fig.colorbar(pc, ax=ax, shrink=0.7)
    fig.suptitle("mid-section |y| < d/2 at the end: " + label, fontsize=9)
    fig.tight_layout()
    name = "failure_" + "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in os.path.basename(folder)) + ".png"
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 1
    out = sys.argv[1]
    found = tests(out)
    if not found:
        print("plot_triaxial.py: no curve.csv under " + out, file=sys.stderr)
        return 1
    plot_curves(out, found)
    plot_mohr(out, found)
    for label, folder, _ in found:
        plot_failure(out, label, folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
