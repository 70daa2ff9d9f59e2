#!/usr/bin/python3
"""Plot one angle-of-repose cross-section written by AorMeasurement::write_section_csv.

Usage: plot_aor_section.py SECTION.csv [OUT.png]

The CSV starts with '#' lines holding key=value metadata (fits and angles), then the rows
kind,signed_radius_m,height_m,in_fit_band,weight with kind 'surface' (surface bins; negative radius
on the far side of the axis) or 'fit' (two end points of each fitted line).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parse(path):
    meta = {}
    rows = []
    with open(path, newline="") as f:
        data_lines = []
        for line in f:
            if line.startswith("#"):
                tokens = line[1:].split()
                if tokens and "=" not in tokens[0]:
                    name, tokens = tokens[0], tokens[1:]
                else:
                    name = "section"
                entry = meta.setdefault(name, {})
                for tok in tokens:
                    if "=" in tok:
                        k, v = tok.split("=", 1)
                        entry[k] = v
            elif line.strip():
                data_lines.append(line)
    reader = csv.DictReader(data_lines)
    expected = ["kind", "signed_radius_m", "height_m", "in_fit_band", "weight"]
    if reader.fieldnames != expected:
        raise SystemExit("%s: header %s, expected %s" % (path, reader.fieldnames, expected))
    for n, row in enumerate(reader, start=2):
        try:
            rows.append((row["kind"], float(row["signed_radius_m"]), float(row["height_m"]),
                         row["in_fit_band"] == "1", float(row["weight"])))
        except (TypeError, ValueError):
            raise SystemExit("%s: bad data row %d: %s" % (path, n, row))
    return meta, rows


def fnum(d, key, default=float("nan")):
    try:
        return float(d.get(key, default))
    except ValueError:
        return default


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    src = argv[1]
    out = argv[2] if len(argv) > 2 else os.path.splitext(src)[0] + ".png"
    meta, rows = parse(src)
    sec = meta.get("section", {})

    fig, ax = plt.subplots(figsize=(9, 5), dpi=110)
    out_x = [r[1] * 1e3 for r in rows if r[0] == "surface" and not r[3]]
    out_y = [r[2] * 1e3 for r in rows if r[0] == "surface" and not r[3]]
    in_pts = [r for r in rows if r[0] == "surface" and r[3]]
    ax.scatter(out_x, out_y, s=10, c="0.65", label="surface (cropped)")
    if in_pts:
        sc = ax.scatter([r[1] * 1e3 for r in in_pts], [r[2] * 1e3 for r in in_pts], s=14,
                        c=[r[4] for r in in_pts], cmap="viridis", vmin=0.0, vmax=1.0,
                        label="surface (fitted; colour = Welsch weight)")
        fig.colorbar(sc, ax=ax, label="Welsch weight")
    fits = [r for r in rows if r[0] == "fit"]
    for side, name in ((1.0, "fit_pos"), (-1.0, "fit_neg")):
        pts = [r for r in fits if (r[1] > 0) == (side > 0) or (r[1] == 0 and side > 0)]
        if len(pts) >= 2:
            ang = fnum(meta.get(name, {}), "angle_deg")
            ax.plot([p[1] * 1e3 for p in pts], [p[2] * 1e3 for p in pts], "r-", lw=2,
                    label="%s: %.2f deg" % ("right" if side > 0 else "left", ang))
    for key in ("fit_z_min_m", "fit_z_max_m"):
        z = fnum(sec, key)
        if z == z:
            ax.axhline(z * 1e3, color="0.4", ls="--", lw=0.8)
    left = fnum(meta.get("fit_neg", {}), "angle_deg")
    right = fnum(meta.get("fit_pos", {}), "angle_deg")
    ax.set_title("Angle of repose, section at azimuth %.1f deg: left %.2f deg, right %.2f deg\n"
                 "mean over %s sides %.2f +- %.2f deg"
                 % (fnum(sec, "azimuth_deg"), left, right, sec.get("n_sides", "?"),
                    fnum(sec, "mean_deg"), fnum(sec, "std_deg")))
    ax.set_xlabel("signed radius from the pile axis (mm)")
    ax.set_ylabel("height (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
