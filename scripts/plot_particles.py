#!/usr/bin/python3
"""A vertical slice through the particles of one regolith VTK frame, as a picture.

Usage: plot_particles.py FRAME.vtp|PARTICLES.pvd [OUT.png] [--half-width D] [--title TEXT]

FRAME is a particles_NNNNNN.vtp written by regolith (io/vtk: XML PolyData, raw appended data,
UInt64 headers); a .pvd collection stands for its last frame. The slice keeps the spheres whose
centre lies within --half-width (m, default: one mean diameter) of the plane y = 0 and draws them
to scale in the x-z plane, coloured by height. OUT defaults to FRAME with .png.
"""
import argparse
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

TYPES = {"Float64": ("d", 8), "Float32": ("f", 4), "Int32": ("i", 4), "Int64": ("q", 8), "UInt64": ("Q", 8)}


def last_frame(pvd):
    root = ET.parse(pvd).getroot()
    files = [d.get("file") for d in root.iter("DataSet")]
    if not files:
        sys.exit("plot_particles: %s lists no frame" % pvd)
    return os.path.join(os.path.dirname(pvd), files[-1])


def read_vtp(path):
    """Arrays of a raw-appended PolyData file by name ('Points' for the points)."""
    with open(path, "rb") as f:
        data = f.read()
    start = data.find(b"<AppendedData")
    if start < 0:
        sys.exit("plot_particles: %s: no AppendedData (not a regolith frame)" % path)
    blob = data.index(b"_", start) + 1
    header = data[:start].decode("utf-8", "replace")
    order = "<" if 'byte_order="LittleEndian"' in header else ">"
    arrays = {}
    in_points = False
    for m in re.finditer(r"<(/?)(Points|DataArray)([^>]*)>", header):
        closing, tag, attrs = m.group(1), m.group(2), m.group(3)
        if tag == "Points":
            in_points = not closing
            continue
        a = dict(re.findall(r'(\w+)="([^"]*)"', attrs))
        if a.get("format") != "appended":
            continue
        code, size = TYPES[a["type"]]
        off = blob + int(a["offset"])
        (nbytes,) = struct.unpack(order + "Q", data[off:off + 8])
        values = struct.unpack(order + code * (nbytes // size), data[off + 8:off + 8 + nbytes])
        arrays["Points" if in_points else a.get("Name", "")] = values
    return arrays


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("frame")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--half-width", type=float, default=0.0)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    path = last_frame(a.frame) if a.frame.endswith(".pvd") else a.frame
    arr = read_vtp(path)
    pts, radius = arr.get("Points"), arr.get("radius")
    if pts is None or radius is None:
        sys.exit("plot_particles: %s has no points or no radius array" % path)
    n = len(radius)
    xs, ys, zs = pts[0::3], pts[1::3], pts[2::3]
    half = a.half_width if a.half_width > 0 else 2 * sum(radius) / max(n, 1)
    keep = [i for i in range(n) if abs(ys[i]) <= half]
    if not keep:
        sys.exit("plot_particles: no particle within %g m of y = 0" % half)
    fig, ax = plt.subplots(figsize=(8, 4))
    circles = [Circle((xs[i], zs[i]), radius[i]) for i in keep]
    pc = PatchCollection(circles, cmap="viridis", edgecolor="k", linewidth=0.2)
    pc.set_array([zs[i] for i in keep])
    ax.add_collection(pc)
    xmin = min(xs[i] - radius[i] for i in keep)
    xmax = max(xs[i] + radius[i] for i in keep)
    zmax = max(zs[i] + radius[i] for i in keep)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(min(0.0, min(zs[i] - radius[i] for i in keep)), zmax * 1.05)
    ax.set_aspect("equal")
    ax.axhline(0.0, color="0.3", linewidth=1)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    fig.colorbar(pc, ax=ax, label="height (m)", shrink=0.8)
    ax.set_title(a.title or "%s: %d of %d particles within %.2g m of y = 0" %
                 (os.path.basename(path), len(keep), n, half), fontsize=9)
    out = a.out or os.path.splitext(path)[0] + ".png"
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
