#!/usr/bin/python3
"""Seed 002's Tables 2 and 3 beside this engine's runs of the paper's model (bench/seed002/run.sh
OUT): reads OUT/table2, OUT/table3_friction and OUT/table3_loose (summary.csv, mohr.csv of
regolith_triaxial) and prints Markdown tables."""
import csv, glob, os, sys

import yaml

# Seed 002, Table 2: confining stress (kPa) -> (peak q sim, exp; strain at peak % sim, exp;
# residual q sim, exp), kPa and %.
TABLE2 = {6.25: (37.2, 40.1, 0.75, 0.78, 6.5, 7.5), 12.5: (98.3, 101.6, 1.46, 1.58, 38, 43),
          25.0: (181.5, 188.2, 1.83, 2.42, 75, 88)}
# Table 3 at 25 kPa: (peak q kPa, strain at peak %, residual q kPa)
TABLE3_POROSITY = {0.30: (466.2, 2.25, 156.5), 0.35: (296.4, 1.98, 113.6), 0.38: (181.5, 1.83, 75.0),
                   0.42: (87.5, 1.35, 36.5)}
TABLE3_FRICTION = {0.20: (172.4, 1.85, 67.5), 0.25: (181.5, 1.83, 70.5), 0.35: (195.3, 1.79, 75.0),
                   0.40: (205.0, 1.77, 77.6)}
PAPER_MOHR = "c = 3.1 kPa, phi = 51.55 deg (the paper's fit of the experiments)"


def rows(path):
    """The batch's summary.csv; without one (a batch stopped before its end), the runs that
    finished, from their result.yaml, in the summary's columns."""
    p = os.path.join(path, "summary.csv")
    if os.path.exists(p):
        return list(csv.DictReader(open(p)))
    out = []
    for y in sorted(glob.glob(os.path.join(path, "run_*", "result.yaml"))):
        r = yaml.safe_load(open(y))
        if not r.get("ok"):
            continue
        d = os.path.basename(os.path.dirname(y))  # run_K_s3_S[_NAME_VALUE]
        parts = d.split("_")
        label = f"{'_'.join(parts[4:-1])}={parts[-1]}" if len(parts) > 4 else ""
        out.append({"label": label, "confining_stress_pa": r["confining_stress"],
                    "peak_deviatoric_stress_pa": r["peak_deviatoric_stress"],
                    "axial_strain_at_peak": r["axial_strain_at_peak"],
                    "residual_deviatoric_stress_pa": r["residual_deviatoric_stress"],
                    "porosity": r["porosity_consolidated"], "bonds_created": r["bonds_created"],
                    "bonds_broken": r["bonds_broken"]})
    return out


def pct(ours, ref):
    return f"{100 * (ours / ref - 1):+.0f} %"


def table2(path, title):
    t2 = rows(path)
    if not t2:
        return t2
    print(f"## {title}\n")
    print("| confining (kPa) | peak q: paper sim / exp / ours (kPa) | strain at peak: paper sim / exp / ours (%) "
          "| residual q: paper sim / exp / ours (kPa) | porosity reached | bonds made, broken |")
    print("|---|---|---|---|---|---|")
    for r in sorted(t2, key=lambda r: float(r["confining_stress_pa"])):
        s3 = float(r["confining_stress_pa"]) / 1e3
        ps, pe, es, ee, rs, re_ = TABLE2.get(round(s3, 2), (float("nan"),) * 6)
        q, e, res = float(r["peak_deviatoric_stress_pa"]) / 1e3, 100 * float(r["axial_strain_at_peak"]), \
            float(r["residual_deviatoric_stress_pa"]) / 1e3
        print(f"| {s3:g} | {ps:g} / {pe:g} / **{q:.1f}** ({pct(q, ps)}) | {es:g} / {ee:g} / **{e:.2f}** "
              f"| {rs:g} / {re_:g} / **{res:.1f}** | {float(r['porosity']):.3f} | {r['bonds_created']}, {r['bonds_broken']} |")
    m = os.path.join(path, "mohr.csv")
    if os.path.exists(m):
        for r in csv.DictReader(open(m)):
            print(f"\nMohr-Coulomb fit of our peaks ({r['group']}): c = {float(r['c_pa']) / 1e3:.1f} kPa, "
                  f"phi = {float(r['phi_deg']):.1f} deg (R^2 {float(r['r_squared']):.3f}); {PAPER_MOHR}.")
    print()
    return t2


def main(out):
    t2 = table2(os.path.join(out, "table2"),
                "Table 2: peak and residual deviatoric stress, axial strain at peak (bond stiffness 1e8 Pa/m)")
    table2(os.path.join(out, "table2_bond_matched"),
           "Table 2 again, the bond as stiff as the contact (bond stiffness = k_n / bond area)")
    table2(os.path.join(out, "table2_bond_friction"),
           "Table 2 again, the bond's shear strength growing with compression (phi-bar = 51.55 deg)")
    print("## Table 3 at 25 kPa: friction and porosity (bond stiffness 1e8 Pa/m)\n")
    print("| sample | peak q: paper / ours (kPa) | strain at peak: paper / ours (%) | residual q: paper / ours (kPa) "
          "| porosity reached |")
    print("|---|---|---|---|---|")
    base = [r for r in t2 if abs(float(r["confining_stress_pa"]) - 25000) < 1]
    fr = [(0.25, r) for r in base] + [(float(r["label"].split("=")[1]), r) for r in rows(os.path.join(out, "table3_friction"))]
    for f, r in sorted(fr, key=lambda x: x[0]):
        p = TABLE3_FRICTION.get(round(f, 2))
        q, e, res = float(r["peak_deviatoric_stress_pa"]) / 1e3, 100 * float(r["axial_strain_at_peak"]), \
            float(r["residual_deviatoric_stress_pa"]) / 1e3
        print(f"| friction {f:.2f} | {p[0]:g} / **{q:.1f}** | {p[1]:g} / **{e:.2f}** | {p[2]:g} / **{res:.1f}** "
              f"| {float(r['porosity']):.3f} |")
    for r in rows(os.path.join(out, "table3_loose")):
        n = float(r["porosity"])
        near = min(TABLE3_POROSITY, key=lambda k: abs(k - n))
        p = TABLE3_POROSITY[near]
        q, e, res = float(r["peak_deviatoric_stress_pa"]) / 1e3, 100 * float(r["axial_strain_at_peak"]), \
            float(r["residual_deviatoric_stress_pa"]) / 1e3
        print(f"| looser (porosity {n:.3f}; paper's nearest {near:.2f}) | {p[0]:g} / **{q:.1f}** | {p[1]:g} / **{e:.2f}** "
              f"| {p[2]:g} / **{res:.1f}** | {n:.3f} |")


if __name__ == "__main__":
    main(sys.argv[1])
