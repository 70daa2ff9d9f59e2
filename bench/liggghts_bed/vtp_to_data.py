#!/usr/bin/env python3
"""Writes a LIGGGHTS data file (atom_style granular) from a regolith particles.vtp (the raw
appended VTK PolyData that regolith writes: UInt64 block headers, little endian).
  vtp_to_data.py particles.vtp DENSITY XLO XHI YLO YHI ZLO ZHI out.data
Positions, diameters, velocities and spins are copied; contact history is not (LIGGGHTS starts
its tangential and rolling springs from zero, hence the warm-up steps of in.bed_run)."""
import re
import struct
import sys

src, rho = sys.argv[1], float(sys.argv[2])
box = [float(v) for v in sys.argv[3:9]]
out = sys.argv[9]
raw = open(src, "rb").read()
head, _, data = raw.partition(b'<AppendedData encoding="raw">')
data = data[data.index(b"_") + 1:]
head = head.decode()
n = int(re.search(r'NumberOfPoints="(\d+)"', head).group(1))


def array(name_pattern):
    m = re.search(r'<DataArray type="(\w+)"' + name_pattern + r'[^>]*offset="(\d+)"', head)
    if not m:
        raise SystemExit(f"{src}: no array matching {name_pattern}")
    kind, off = m.group(1), int(m.group(2))
    size = struct.unpack_from("<Q", data, off)[0]
    fmt = {"Float64": "d", "Int64": "q", "Int32": "i"}[kind]
    count = size // struct.calcsize(fmt)
    return struct.unpack_from(f"<{count}{fmt}", data, off + 8)


r = array(r' Name="radius"')
v = array(r' Name="velocity"')
w = array(r' Name="angular_velocity"')
x = array(r' NumberOfComponents="3" format="appended"(?! Name)')  # the Points array has no name
assert len(r) == n and len(x) == 3 * n, (len(r), len(x), n)
with open(out, "w") as f:
    f.write(f"LIGGGHTS data from {src}\n\n{n} atoms\n1 atom types\n\n")
    f.write(f"{box[0]} {box[1]} xlo xhi\n{box[2]} {box[3]} ylo yhi\n{box[4]} {box[5]} zlo zhi\n\nAtoms\n\n")
    for i in range(n):
        f.write(f"{i + 1} 1 {2 * r[i]:.17g} {rho:.17g} {x[3 * i]:.17g} {x[3 * i + 1]:.17g} {x[3 * i + 2]:.17g}\n")
    f.write("\nVelocities\n\n")
    for i in range(n):
        f.write(f"{i + 1} {v[3 * i]:.17g} {v[3 * i + 1]:.17g} {v[3 * i + 2]:.17g} "
                f"{w[3 * i]:.17g} {w[3 * i + 1]:.17g} {w[3 * i + 2]:.17g}\n")
print(f"wrote {out}: {n} grains")
