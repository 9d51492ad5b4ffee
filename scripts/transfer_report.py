#!/usr/bin/env python3
"""The report of scripts/transfer-study.sh: a calibrated case's results on packings it was not
calibrated on, as errors against its targets. Usage: transfer_report.py CASE.yaml OUT_DIR"""
import csv
import os
import statistics
import sys

import yaml  # python3-yaml (a dependency of python3-matplotlib's stack on Debian)

QUANTITIES = [  # (label, test, column, target key, scale)
    ("E (GPa)", "elastic", "young_modulus", "young_modulus", 1e-9),
    ("ν", "elastic", "poisson_ratio", "poisson_ratio", 1),
    ("fc (MPa)", "compression", "peak_stress", "compressive_strength", 1e-6),
    ("ft (MPa)", "tension", "peak_stress", "tensile_strength", 1e-6),
    ("D0.5 (1e-3)", "compression", "ductility_D05", "ductility_D05", 1e3),
]


def rows(folder):
    path = os.path.join(folder, "sweep.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if not r.get("error")]


def value(r, column):
    v = r.get(column, "")
    return float(v) if v not in ("", None) else None


def error(v, target):
    return "–" if v is None or not target else f"{100 * (v - target) / target:+.1f} %"


def main():
    case_file, out = sys.argv[1], sys.argv[2]
    with open(case_file) as f:
        # PyYAML reads 30e9 (no dot) as a string: every target is a number.
        targets = {k: float(v) for k, v in ((yaml.safe_load(f) or {}).get("targets", {}) or {}).items()}
    print(f"# What transfers: `{case_file}` on packings it was not calibrated on\n")
    seeds = rows(os.path.join(out, "seeds"))
    if seeds:
        print("## Seeds\n")
        print("| quantity | values | mean | sd | sd / mean | target | mean's error |")
        print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
        for label, test, column, key, scale in QUANTITIES:
            vs = [value(r, column) for r in seeds if r["test"] == test]
            vs = [v for v in vs if v is not None]
            if not vs:
                continue
            mean = statistics.mean(vs)
            sd = statistics.stdev(vs) if len(vs) > 1 else 0.0
            target = targets.get(key)
            print(f"| {label} | {', '.join(f'{v * scale:.4g}' for v in vs)} | {mean * scale:.4g} | {sd * scale:.3g} | "
                  f"{100 * sd / abs(mean):.1f} % | {f'{target * scale:.4g}' if target else '–'} | {error(mean, target)} |")
        print()
    for name, key, title in (("resolution", "specimen.tets_per_width", "Resolution (tets per width)"),
                             ("sizes", "specimen.size", "Specimen size H x L x W (m)")):
        rs = rows(os.path.join(out, name))
        if not rs:
            continue
        print(f"## {title}\n")
        print("| " + key + " | test | E (GPa) | error E | ν | error ν | peak (MPa) | error ft |")
        print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
        for r in rs:
            e, nu, peak = value(r, "young_modulus"), value(r, "poisson_ratio"), value(r, "peak_stress")
            ft_error = error(peak, targets.get("tensile_strength")) if r["test"] == "tension" else "–"
            print(f"| {r[key]} | {r['test']} | {e * 1e-9:.2f} | {error(e, targets.get('young_modulus'))} | {nu:.4f} | "
                  f"{error(nu, targets.get('poisson_ratio'))} | {peak * 1e-6:.3f} | {ft_error} |")
        print()


if __name__ == "__main__":
    main()
