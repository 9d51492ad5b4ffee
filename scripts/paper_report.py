#!/usr/bin/python3
"""The paper's tables and figures side by side with cdem's (scripts/reproduce-paper.sh).

    /usr/bin/python3 scripts/paper_report.py RUNS_DIR OUT.md FIGURE_DIR

RUNS_DIR holds the studies of reproduce-paper.sh (cdem sweep and cdem run outputs). Writes OUT.md
and one PNG per figure into FIGURE_DIR. The paper's values are those of Omar & Daudeville,
Buildings 2026, 16(13), 2601 (Tables 1-7), as printed; its relative errors are unsigned.
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import csv
import datetime
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_elastic_fit  # noqa: E402  (scripts/plot_elastic_fit.py: the Fig. 8 plot, also cdem calibrate's)

E_TARGET, NU_TARGET = 30e9, 0.20  # Table 3, C50: the targets of Tables 1, 2 and 4
# Table 1: tets per width -> (DEs, err nu %, err E %), base-model alpha, beta, gamma.
TABLE1 = {5: (16405, 0.23, 3.5), 6: (24426, 1.4, 5.17), 7: (48243, 0.43, 5.93)}
# Table 2: (H, L, W) m -> (nu, E GPa, err nu %, err E %); loading along H.
TABLE2 = {(0.6, 0.3, 0.3): (0.2081, 31.14, 4.05, 3.8), (0.4, 0.4, 0.4): (0.2097, 31.38, 4.85, 4.6),
          (0.25, 0.5, 0.5): (0.1969, 30.73, 1.55, 2.43), (0.25, 0.25, 0.25): (0.2123, 29.06, 5.9, 3.13)}
# Table 4: beta_r -> (err E %, err nu %), alpha, beta, gamma = 4.4, 3.34, 4.57.
TABLE4 = {1: (0.07, 0.31), 10: (0.13, 1.5), 20: (0.38, 1.05), 30: (0.85, 1.1), 40: (0.96, 2.45), 50: (0.91, 2.45),
          60: (9.88, 27.8)}
# Tables 3, 5 and 6: per concrete, the measured E, nu, fc, ft, D0.5 and the paper's simulated fc, ft, D0.5.
CONCRETES = {
    "c50_reference": dict(name="C50", E=30, nu=0.20, fc=67, ft=4.7, D05=1.45, fc_num=67, ft_num=4.72, D05_num=1.97,
                          T=3.65, C0=14, zeta=13),
    "r30a7_dry": dict(name="R30A7 dry", E=26, nu=0.16, fc=42, ft=3.8, D05=1.56, fc_num=41.6, ft_num=3.81,
                      D05_num=2.48, T=2.3, C0=4.5, zeta=6),
    "r30a7_wet42": dict(name="R30A7 wet (42 %)", E=25, nu=0.16, fc=33.8, ft=3.0, D05=2.24, fc_num=34.2,
                        ft_num=2.98, D05_num=2.43, T=2.1, C0=4.0, zeta=4),
}
TABLE7 = {4: (0.58, 8630, 0.601), 7: (0.34, 48243, 0.611)}  # tets per width -> mean R cm, DEs, compactness


def read_sweep(path):
    with open(os.path.join(path, "sweep.csv"), newline="") as f:
        return list(csv.DictReader(f))


def summary(path):
    with open(os.path.join(path, "summary.json")) as f:
        return json.load(f)


def curve(path):
    """axial strain (1e-3), stress (MPa) of one curve.csv."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data["strain_axial"] * 1e3, data["stress_axial"] / 1e6


def err(value, target):
    return 100.0 * (value - target) / target


def wall_seconds(runs):
    """The wall time of every test under RUNS_DIR (summary.json files), by study."""
    out = {}
    for study in sorted(os.listdir(runs)):
        total = 0.0
        for root, _, files in os.walk(os.path.join(runs, study)):
            if "calibration.json" in files:
                with open(os.path.join(root, "calibration.json")) as f:
                    total += json.load(f)["test_seconds"]  # kept across --resume, unlike wall_seconds
            elif "summary.json" in files and "evaluations" not in root:
                s = summary(root)
                total += sum(s[t]["wall_seconds"] for t in ("elastic", "compression", "tension") if t in s)
        if total:
            out[study] = total
    return out


def save(fig, figures, name):
    fig.tight_layout()
    path = os.path.join(figures, name)
    fig.savefig(path + ".tmp.png", dpi=110)
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    return name


def table1(runs, md):
    rows = read_sweep(os.path.join(runs, "table1"))
    md.append("## Table 1: refinement (elastic test, E and ν)\n")
    md.append("The reference prism meshed with 4 to 7 tetrahedra across its 0.20 m width, the paper's MTL α, β, γ "
              "(4.4, 3.34, 4.57) and βr = 5. The paper's Table 1 used the base model; its errors are unsigned.\n")
    md.append("| tets per width | DEs (cdem) | DEs (paper) | E (GPa) | error E | paper | ν | error ν | paper |")
    md.append("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    out = []
    for r in rows:
        tets = int(float(r["specimen.tets_per_width"]))
        n = summary(os.path.join(runs, "table1", r["run"]))["specimen"]["n_particles"]
        E, nu = float(r["young_modulus"]), float(r["poisson_ratio"])
        paper = TABLE1.get(tets)
        md.append(f"| {tets} | {n} | {paper[0] if paper else '8 630 (reference)'} | {E / 1e9:.2f} | {err(E, E_TARGET):+.1f} % "
                  f"| {paper[2] if paper else '–'} % | {nu:.4f} | {err(nu, NU_TARGET):+.1f} % | "
                  f"{paper[1] if paper else '–'} % |")
        out.append((tets, E, nu))
    md.append("")
    return out


def table2(runs, md, reference):
    rows = read_sweep(os.path.join(runs, "table2"))
    md.append("## Table 2: specimen size and shape (elastic test)\n")
    md.append("H x L x W with the loading along H, at the reference DE size (element size 0.05 m), platens of "
              "0.025 m at each end. The reference prism (0.45 x 0.20 x 0.20 m) is the first row of Table 1.\n")
    md.append("| H x L x W (m) | DEs | E (GPa) | paper | error E | paper | ν | paper | error ν | paper |")
    md.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    out = []
    for r in rows:
        size = tuple(json.loads(r["specimen.size"]))
        n = summary(os.path.join(runs, "table2", r["run"]))["specimen"]["n_particles"]
        E, nu = float(r["young_modulus"]), float(r["poisson_ratio"])
        p = TABLE2[size]
        md.append(f"| {' x '.join(f'{x:g}' for x in size)} | {n} | {E / 1e9:.2f} | {p[1]} | {err(E, E_TARGET):+.1f} % | "
                  f"{p[3]} % | {nu:.4f} | {p[0]} | {err(nu, NU_TARGET):+.1f} % | {p[2]} % |")
        out.append((size, E, nu))
    ref = [e for t, e, _ in reference if t == 4]
    if ref:
        by_width = sorted([(0.20, ref[0])] + [(s[2], e) for s, e, _ in out if s[0] >= 0.4])
        rising = all(b[1] > a[1] for a, b in zip(by_width, by_width[1:]))
        md.append(f"\nE against the width of the specimens at least as long as wide (0.20 m reference, then "
                  f"{', '.join(f'{w:g} m' for w, _ in by_width[1:])}): "
                  f"{', '.join(f'{e / 1e9:.2f}' for _, e in by_width)} GPa, "
                  f"{'rising with the size, as in the paper' if rising else 'not monotonic'}.")
    md.append("")
    return out


def table4(runs, md):
    rows = read_sweep(os.path.join(runs, "table4"))
    md.append("## Table 4: rolling stiffness βr and the elastic constants\n")
    md.append("| βr | E (GPa) | error E | paper | ν | error ν | paper |")
    md.append("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        br = float(r["material.mtl.beta_r"])
        E, nu = float(r["young_modulus"]), float(r["poisson_ratio"])
        p = TABLE4.get(int(br))
        md.append(f"| {br:g} | {E / 1e9:.2f} | {err(E, E_TARGET):+.2f} % | {p[0] if p else '–'} % | {nu:.4f} | "
                  f"{err(nu, NU_TARGET):+.2f} % | {p[1] if p else '–'} % |")
    md.append("")


def figure8(runs, md, figures):
    rows = read_sweep(os.path.join(runs, "fig8"))
    k = np.array([float(r["material.stiffness_ratio"]) for r in rows])
    nu = np.array([float(r["poisson_ratio"]) for r in rows])
    E = np.array([float(r["young_modulus"]) for r in rows])
    # The fit of cdem calibrate (calibration/elastic_identification.cpp): alpha from the linear form
    # alpha nu = 1 - kappa - kappa nu, then beta + gamma kappa = E / E_input (alpha + kappa), both by least squares.
    alpha = float(np.sum(nu * (1 - k - k * nu)) / np.sum(nu * nu))
    gamma, beta = np.polyfit(k, E / E_TARGET * (alpha + k), 1)
    E0 = E[np.argmax(k)]
    name = "fig08_elastic_identification.png"
    plot_elastic_fit.plot(k, E / E_TARGET, nu, (alpha, beta, gamma, "fit"), os.path.join(figures, name),
                          reference=(4.24, 3.4524, 5.04, "paper"))
    md.append("## Figure 8: identification of α, β, γ (base model, Kn = E Sint / D, Ks = κ Kn)\n")
    md.append(f"![Figure 8](paper-reproduction/{name})\n")
    md.append("| κ = Ks/Kn | E (GPa) | E / E0 | ν |")
    md.append("| ---: | ---: | ---: | ---: |")
    for a, b, c in zip(k, E, nu):
        md.append(f"| {a:g} | {b / 1e9:.2f} | {b / E0:.4f} | {c:.4f} |")
    md.append(f"\nOn cdem's reference packing the fit gives α = {alpha:.3f}, β = {beta:.3f}, γ = {gamma:.3f} "
              f"(the paper's packing: 4.24, 3.4524, 5.04). With the paper's α the target ν = 0.2 needs κ = "
              f"{(1 - 4.24 * 0.2) / 1.2:.3f}, where cdem's packing gives ν = "
              f"{(1 - (1 - 4.24 * 0.2) / 1.2) / (alpha + (1 - 4.24 * 0.2) / 1.2):.3f}.\n")


def poisson_two_ways(test_dir):
    """nu of an elastic test (loaded along x) from its last damage snapshot, by cdem's least-squares fit and by
    the paper's average of per-DE ratios u_k / (x_k - x_centre) (section 2.3), over the specimen DEs deeper than 2
    mean radii (the per-DE ratios also leave out the DEs within 2 mean radii of the centre planes: the "neutral
    axis"). Raises ValueError when the snapshot has no axial strain."""
    import glob
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(sorted(glob.glob(os.path.join(test_dir, "damage_*.vtu")))[-1])
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    u = vtk_to_numpy(data.GetArray("displacement"))
    x = vtk_to_numpy(grid.GetPoints().GetData()) - u  # the initial centres
    radius, group = vtk_to_numpy(data.GetArray("radius")), vtk_to_numpy(data.GetArray("group"))
    specimen = group == 0
    lo, hi = x[specimen].min(0), x[specimen].max(0)
    margin = 2 * radius.mean()
    inside = specimen & np.all((x > lo + margin) & (x < hi - margin), axis=1)
    axis, lateral = 0, [1, 2]  # the virtual lab loads along x (src/lab/measurements.hpp)
    design = np.c_[np.ones(inside.sum()), x[inside] - x[inside].mean(0)]
    gradient = np.linalg.lstsq(design, u[inside], rcond=None)[0][1:].T
    centre = 0.5 * (lo + hi)
    ratio = []
    for k in range(3):
        offset = x[:, k] - centre[k]
        keep = inside & (np.abs(offset) > margin)
        ratio.append(np.mean(u[keep, k] / offset[keep]))
    if not (np.isfinite(gradient[axis, axis]) and gradient[axis, axis] != 0 and np.isfinite(ratio[axis])
            and ratio[axis] != 0):
        raise ValueError("no axial strain in the snapshot")
    nu_fit = -np.mean([gradient[k, k] for k in lateral]) / gradient[axis, axis]
    nu_average = -np.mean([ratio[k] for k in lateral]) / ratio[axis]
    return nu_fit, nu_average, int(inside.sum())


def poisson_ratio_study(runs, md, reference):
    """What moves nu on this packing: the estimator, the coordination, the compactness and the mesh."""
    ref = [(E, nu) for t, E, nu in reference if t == 4]
    md.append("## Why ν stays high: what moves it on this packing\n")
    md.append("ν of the reference prism (Table 1's first row) against what could explain its +9 %, each an elastic test "
              "with the paper's MTL α, β, γ and βr = 5, one setting changed at a time (study `nu_*`).\n")
    md.append("| change | E (GPa) | ν | error ν |")
    md.append("| --- | ---: | ---: | ---: |")
    if ref:
        md.append(f"| none (the reference) | {ref[0][0] / 1e9:.2f} | {ref[0][1]:.4f} | {err(ref[0][1], NU_TARGET):+.1f} % |")
    runs_of_4 = [r["run"] for r in read_sweep(os.path.join(runs, "table1"))
                 if int(float(r["specimen.tets_per_width"])) == 4]
    estimators = None
    try:
        estimators = poisson_two_ways(os.path.join(runs, "table1", runs_of_4[0], "elastic"))
    except (ImportError, OSError, IndexError, ValueError) as e:
        print(f"paper_report: the per-DE estimate of nu is left out ({e})", file=sys.stderr)
    if estimators:
        nu_fit, nu_average, n = estimators
        md.append(f"| the paper's estimator: the average of the {n} interior DEs' ratios u/(x - x_centre) instead of "
                  f"the least-squares fit ({nu_fit:.4f} over the same DEs) | – | {nu_average:.4f} | "
                  f"{err(nu_average, NU_TARGET):+.1f} % |")
    for study, key, label in (("nu_coordination", "specimen.coordination", "coordination Z over the interior"),
                              ("nu_compactness", "specimen.target_compactness", "target compactness (0.615)"),
                              ("nu_mesh", "specimen.box_mesh", "box mesh (structured)")):
        folder = os.path.join(runs, study)
        if not os.path.exists(os.path.join(folder, "sweep.csv")):
            continue
        for r in read_sweep(folder):
            E, nu = float(r["young_modulus"]), float(r["poisson_ratio"])
            md.append(f"| {label} = {r[key]} | {E / 1e9:.2f} | {nu:.4f} | {err(nu, NU_TARGET):+.1f} % |")
    spread = []
    for name, values in (("the refinement (Table 1)", [nu for _, _, nu in reference]),
                         ("βr (Table 4)", [float(r["poisson_ratio"]) for r in read_sweep(os.path.join(runs, "table4"))])):
        if values:
            spread.append(f"{min(values):.4f}-{max(values):.4f} over {name}")
    md.append(f"\nν spans {' and '.join(spread)}. Only the coordination moves it much, "
              "and E with it (E nearly doubles from Z = 10 to 14); Z = 12 is the paper's. With the paper's "
              "α, β, γ, ν = 0.20 needs another fabric than this packing's; the paper's own modifications of the "
              "packing, which may make the difference, are not described (section 2.1: \"some modifications ... to "
              "better represent contour lines and corners\").")
    calibration = os.path.join(runs, "calibrate_c50", "calibration.json")
    if os.path.exists(calibration):
        with open(calibration) as f:
            achieved = json.load(f)["achieved"]["poisson_ratio"]
        md[-1] += (f" `cdem calibrate` identifies α, β, γ on this packing and reaches ν = {achieved:.4f} for C50 "
                   f"({err(achieved, NU_TARGET):+.2f} %, below).")
    md.append("")


def curve_panel(ax, items, title):
    for path, label in items:
        if os.path.exists(path):
            x, y = curve(path)
            ax.plot(x, y, label=label)
    ax.set_title(title)
    ax.set_xlabel("axial strain (1e-3)")
    ax.set_ylabel("stress (MPa)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def sweep_curves(runs, study, test, key, fmt):
    return [(os.path.join(runs, study, r["run"], test, "curve.csv"), fmt(r[key]))
            for r in read_sweep(os.path.join(runs, study)) if r["test"] == test]


def figures_curves(runs, md, figures):
    c50 = os.path.join(runs, "table6_c50_reference")
    # Figure 9 against 17: the MTL in compression.
    fig, ax = plt.subplots(figsize=(6, 4.5))
    curve_panel(ax, [(os.path.join(runs, "fig9", "compression", "curve.csv"), "without the MTL (Fig. 9)"),
                     (os.path.join(c50, "compression", "curve.csv"), "with the MTL, βr = η = 5 (Fig. 17)")],
                "C50 compression, the paper's Table 5 set")
    name = save(fig, figures, "fig09_17_compression_mtl.png")
    no, yes = summary(os.path.join(runs, "fig9"))["compression"], summary(c50)["compression"]
    md.append("## Figures 9 and 17: compression without and with the MTL\n")
    md.append(f"![Figures 9 and 17](paper-reproduction/{name})\n")
    d_no, d_yes = no["ductility_D05"], yes["ductility_D05"]
    md.append(f"fc {no['peak_stress'] / 1e6:.1f} MPa without the MTL, {yes['peak_stress'] / 1e6:.1f} MPa with it; "
              f"D0.5 {d_no * 1e3 if d_no else float('nan'):.3g}e-3 and {d_yes * 1e3 if d_yes else float('nan'):.3g}e-3"
              f"{f' (x{d_yes / d_no:.1f})' if d_no and d_yes else ''}.\n")
    for study, key, title, fmt in [
            ("fig10", "material.softening", "Figure 10: softening ζ (base model)", lambda v: f"ζ = {v}"),
            ("fig11", "specimen.coordination", "Figure 11: coordination number (base model)", lambda v: f"Z = {v}")]:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        curve_panel(ax[0], sweep_curves(runs, study, "compression", key, fmt), "compression")
        curve_panel(ax[1], sweep_curves(runs, study, "tension", key, fmt), "tension")
        name = save(fig, figures, f"{study}.png")
        md.append(f"## {title}\n")
        md.append(f"![{title}](paper-reproduction/{name})\n")
        md.append(f"| {key} | fc (MPa) | D0.5 (1e-3) | ft (MPa) | fc/ft |")
        md.append("| ---: | ---: | ---: | ---: | ---: |")
        rows = read_sweep(os.path.join(runs, study))
        for v in dict.fromkeys(r[key] for r in rows):
            c = next(r for r in rows if r[key] == v and r["test"] == "compression")
            t = next(r for r in rows if r[key] == v and r["test"] == "tension")
            fc, ft = float(c["peak_stress"]) / 1e6, float(t["peak_stress"]) / 1e6
            d = f"{float(c['ductility_D05']) * 1e3:.3g}" if c["ductility_D05"] else "–"
            md.append(f"| {v} | {fc:.1f} | {d} | {ft:.2f} | {fc / ft:.1f} |")
        md.append("")
    # Figure 15.
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    curve_panel(ax[0], sweep_curves(runs, "fig15_beta_r", "compression", "material.mtl.beta_r", lambda v: f"βr = {v}"),
                "η = 5")
    curve_panel(ax[1], sweep_curves(runs, "fig15_eta", "compression", "material.mtl.eta", lambda v: f"η = {v}"),
                "βr = 5")
    name = save(fig, figures, "fig15_mtl_parameters.png")
    md.append("## Figure 15: βr and η in compression (T = 4 MPa, C0 = 12 MPa, ζ = 12)\n")
    md.append(f"![Figure 15](paper-reproduction/{name})\n")
    md.append("| study | value | fc (MPa) | D0.5 (1e-3) |")
    md.append("| --- | ---: | ---: | ---: |")
    for study, key in (("fig15_beta_r", "material.mtl.beta_r"), ("fig15_eta", "material.mtl.eta")):
        for r in read_sweep(os.path.join(runs, study)):
            d = f"{float(r['ductility_D05']) * 1e3:.3g}" if r["ductility_D05"] else "–"
            md.append(f"| {key} | {r[key]} | {float(r['peak_stress']) / 1e6:.1f} | {d} |")
    md.append("")
    # Figure 16.
    fig, ax = plt.subplots(figsize=(6, 4.5))
    curve_panel(ax, [(os.path.join(runs, "fig16", "tension", "curve.csv"), "without the MTL"),
                     (os.path.join(c50, "tension", "curve.csv"), "with the MTL")], "C50 tension")
    name = save(fig, figures, "fig16_tension_mtl.png")
    ft_no, ft_yes = summary(os.path.join(runs, "fig16"))["tension"]["peak_stress"], summary(c50)["tension"]["peak_stress"]
    md.append("## Figure 16: the MTL in tension\n")
    md.append(f"![Figure 16](paper-reproduction/{name})\n")
    md.append(f"ft {ft_no / 1e6:.2f} MPa without the MTL, {ft_yes / 1e6:.2f} MPa with it ({err(ft_yes, ft_no):+.1f} %).\n")


def table6(runs, md, figures):
    md.append("## Tables 5 and 6, Figures 17-19: the three concretes with the paper's Table 5 parameters\n")
    md.append("Each concrete on the reference prism with its Table 3 E and ν, Table 5's T, C0 and ζ, βr = η = 5 and "
              "the MTL α, β, γ. 'paper' is the paper's simulation (Table 6), 'measured' the experiment.\n")
    md.append("| concrete | T, C0 (MPa), ζ | E (GPa) | ν | fc (MPa) | paper | measured | ft (MPa) | paper | measured | "
              "fc/ft | D0.5 (1e-3) | paper | measured |")
    md.append("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for k, (key, c) in enumerate(CONCRETES.items()):
        s = summary(os.path.join(runs, f"table6_{key}"))
        E, nu = s["elastic"]["young_modulus"], s["elastic"]["poisson_ratio"]
        fc, ft = s["compression"]["peak_stress"] / 1e6, s["tension"]["peak_stress"] / 1e6
        d = s["compression"]["ductility_D05"]
        md.append(f"| {c['name']} | {c['T']}, {c['C0']}, {c['zeta']} | {E / 1e9:.2f} ({err(E / 1e9, c['E']):+.0f} %) | "
                  f"{nu:.3f} | {fc:.1f} ({err(fc, c['fc']):+.0f} %) | {c['fc_num']} | {c['fc']} | "
                  f"{ft:.2f} ({err(ft, c['ft']):+.0f} %) | {c['ft_num']} | {c['ft']} | {fc / ft:.1f} | "
                  f"{d * 1e3 if d else float('nan'):.2f} | {c['D05_num']} | {c['D05']} |")
        folder = os.path.join(runs, f"table6_{key}")
        curve_panel(ax[k], [(os.path.join(folder, "compression", "curve.csv"), "compression"),
                            (os.path.join(folder, "tension", "curve.csv"), "tension")], c["name"])
        ax[k].axhline(c["fc"], color="C0", linestyle=":", linewidth=1)
        ax[k].axhline(c["ft"], color="C1", linestyle=":", linewidth=1)
    name = save(fig, figures, "fig17_19_concretes.png")
    md.append(f"\n![Figures 17-19](paper-reproduction/{name})\n")
    md.append("Dotted lines: the measured fc and ft (Table 3).\n")


def table7(runs, md, figures):
    rows = read_sweep(os.path.join(runs, "table7"))
    md.append("## Table 7 and Figure 20: tension of R30A7 wet at two mean radii\n")
    md.append("| tets per width | mean R (cm) | paper | DEs | paper | compactness | paper | ft (MPa) |")
    md.append("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    items, ft = [], []
    for r in rows:
        tets = int(float(r["specimen.tets_per_width"]))
        sp = summary(os.path.join(runs, "table7", r["run"]))["specimen"]
        p = TABLE7[tets]
        ft.append(float(r["peak_stress"]))
        md.append(f"| {tets} | {sp['radius_mean'] * 100:.3f} | {p[0]} | {sp['n_particles']} | {p[1]} | "
                  f"{sp['compactness']:.3f} | {p[2]} | {ft[-1] / 1e6:.3f} |")
        items.append((os.path.join(runs, "table7", r["run"], "tension", "curve.csv"),
                      f"mean R {sp['radius_mean'] * 100:.2f} cm, {sp['n_particles']} DEs"))
    if len(ft) == 2:
        md.append(f"\nThe two ft differ by {abs(err(ft[1], ft[0])):.1f} %.")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    curve_panel(ax, items, "R30A7 wet (42 %), tension")
    name = save(fig, figures, "fig20_tension_two_radii.png")
    md.append(f"\n![Figure 20](paper-reproduction/{name})\n")


def calibrations(runs, md):
    """Our Tables 5 and 6: each concrete calibrated on this packing (cdem calibrate)."""
    found = [(key, os.path.join(runs, f"calibrate_{key.replace('_reference', '')}", "calibration.json"))
             for key in CONCRETES]
    found = [(k, p) for k, p in found if os.path.exists(p)]
    if not found:
        return
    md.append("## Tables 5 and 6 again: the three concretes calibrated on this packing (`cdem calibrate`)\n")
    md.append("Beyond the paper: `cdem calibrate examples/calibrate_<concrete>.yaml` (targets: Table 3, D0.5 of "
              "Table 6, the fib Model Code 2010 G_F = 73 fcm^0.18; tolerances 1 % on E, ν, fc, ft and 10 % on G_F and "
              "D0.5; βr = 5).\n")
    md.append("| concrete | E_in (GPa) | ν_in | α | β | γ | T (MPa) | paper | C0 (MPa) | paper | ζ | paper | η | paper |")
    md.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    results = []
    for key, path in found:
        with open(path) as f:
            j = json.load(f)
        c, p = CONCRETES[key], j["parameters"]
        mm = p["micro_macro"]
        md.append(f"| {c['name']} | {p['young_modulus'] / 1e9:.3f} | {p['poisson_ratio']:.4f} | {mm['alpha']:.3f} | "
                  f"{mm['beta']:.3f} | {mm['gamma']:.3f} | {p['tension_cutoff'] / 1e6:.3f} | {c['T']} | "
                  f"{p['cohesion'] / 1e6:.2f} | {c['C0']} | {p['softening']:.2f} | {c['zeta']} | {p['mtl']['eta']:.2f} | 5 |")
        results.append((c, j))
    md.append("")
    md.append("| concrete | E (GPa) | ν | fc (MPa) | error | paper's error | ft (MPa) | error | paper's error | G_F (J/m²) "
              "| D0.5 (1e-3) | measured | error | paper's error | tests | tests' wall time (s) | converged |")
    md.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
              "| ---: | --- |")
    for c, j in results:
        a, t = j["achieved"], j["targets"]

        def e(k):
            return f"{100 * j['errors'][k]:+.2f} %" if j["errors"].get(k) is not None else "–"
        d = a["ductility_D05"]
        md.append(f"| {c['name']} | {a['young_modulus'] / 1e9:.3f} | {a['poisson_ratio']:.4f} | "
                  f"{a['compressive_strength'] / 1e6:.2f} | {e('compressive_strength')} | "
                  f"{abs(err(c['fc_num'], c['fc'])):.1f} % | {a['tensile_strength'] / 1e6:.3f} | {e('tensile_strength')} | "
                  f"{abs(err(c['ft_num'], c['ft'])):.1f} % | {a['fracture_energy'] or float('nan'):.0f} | "
                  f"{d * 1e3 if d else float('nan'):.3f} | {c['D05']} | {e('ductility_D05')} | "
                  f"{abs(c['D05_num'] - c['D05']) / c['D05_num'] * 100:.0f} % | {len(j['evaluations'])} | "
                  f"{j['test_seconds']:.0f} | {'yes' if j['converged'] else 'no: ' + j.get('stopped', '')} |")
    md.append("\nThe paper's D0.5 errors are relative to its simulated value (Table 6's arithmetic); ours to the "
              "measured one.\n")


def seeds(runs, md):
    """The calibrated C50 on five jittered grids: mean and standard deviation of E, nu, fc, ft, D0.5."""
    folder = os.path.join(runs, "seeds_c50")
    if not os.path.exists(os.path.join(folder, "sweep.csv")):
        return
    rows = read_sweep(folder)
    by = {t: [r for r in rows if r["test"] == t] for t in ("elastic", "compression", "tension")}
    values = {"E (GPa)": [float(r["young_modulus"]) / 1e9 for r in by["elastic"]],
              "ν": [float(r["poisson_ratio"]) for r in by["elastic"]],
              "fc (MPa)": [float(r["peak_stress"]) / 1e6 for r in by["compression"]],
              "ft (MPa)": [float(r["peak_stress"]) / 1e6 for r in by["tension"]],
              "D0.5 (1e-3)": [float(r["ductility_D05"]) * 1e3 for r in by["compression"] if r["ductility_D05"]]}
    md.append("## Scatter over packings: the calibrated C50 on five seeds\n")
    md.append("`cdem sweep out/paper/calibrate_c50/calibrated.yaml --set specimen.mesh_jitter=0.1 --vary "
              "specimen.seed=1,2,3,4,5`: the grid's nodes moved by up to a tenth of a cell, a different packing per "
              "seed (on the exact grid the seed changes nothing). The calibration point is the exact grid.\n")
    path = os.path.join(runs, "calibrate_c50", "calibration.json")
    achieved = json.load(open(path))["achieved"] if os.path.exists(path) else {}
    exact = {"E (GPa)": achieved.get("young_modulus", 0) / 1e9, "ν": achieved.get("poisson_ratio", 0),
             "fc (MPa)": achieved.get("compressive_strength", 0) / 1e6,
             "ft (MPa)": achieved.get("tensile_strength", 0) / 1e6,
             "D0.5 (1e-3)": (achieved.get("ductility_D05") or 0) * 1e3}
    md.append("| quantity | seeds 1-5 | mean | sd | sd / mean | exact grid (calibrated) |")
    md.append("| --- | --- | ---: | ---: | ---: | ---: |")
    for k, v in values.items():
        if not v:
            continue
        a = np.asarray(v)
        sd = a.std(ddof=1) if len(a) > 1 else 0.0
        md.append(f"| {k} | {', '.join(f'{x:.4g}' for x in a)} | {a.mean():.4g} | {sd:.3g} | {100 * sd / a.mean():.1f} % | "
                  f"{exact[k]:.4g} |")
    md.append("")


def transfer(md, doc=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "transfer.md")):
    """What transfers: docs/transfer.md (scripts/transfer-study.sh's measurements of the calibrated C50 on
    other seeds, resolutions and sizes: the paper's Tables 1, 2 and 7 with a set calibrated on the
    reference prism), its sections one level down."""
    if not os.path.exists(doc):
        return
    with open(doc) as f:
        lines = f.read().splitlines()
    md.append("## What transfers: Tables 1, 2 and 7 with the set calibrated on the reference prism\n")
    md.append("From [transfer.md](transfer.md) (`scripts/transfer-study.sh`), on the defaults of 0.3 (jittered grid, "
              "linked skin, frictionless platens); the rows above use the paper's own parameters.\n")
    for line in lines[1:]:
        md.append("#" + line if line.startswith("## ") else line)
    md.append("")


def main(runs, out_md, figures):
    os.makedirs(figures, exist_ok=True)
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    except OSError:
        commit = "?"
    md = ["# The paper's tables and figures, reproduced\n",
          f"Written by `scripts/reproduce-paper.sh` (commit {commit}, {datetime.date.today().isoformat()}) from the runs "
          f"in `{runs}`. Every run uses the paper's own parameters on cdem's packing (the reference prism "
          "0.45 x 0.20 x 0.20 m, 4 tetrahedra per width, Z = 12 over the interior DEs, linked DE platens free to slide, `platen_lateral: free`); "
          "nothing is tuned here. The errors of cdem are signed, relative to the measured values (Table 3); "
          "the paper's are unsigned, as printed.\n"]
    reference = table1(runs, md)
    table2(runs, md, reference)
    table4(runs, md)
    figure8(runs, md, figures)
    poisson_ratio_study(runs, md, reference)
    table6(runs, md, figures)
    table7(runs, md, figures)
    figures_curves(runs, md, figures)
    calibrations(runs, md)
    seeds(runs, md)
    transfer(md)
    seconds = wall_seconds(runs)
    md.append("## Cost\n")
    md.append("| study | wall time of its tests (s) |")
    md.append("| --- | ---: |")
    for study, s in seconds.items():
        md.append(f"| {study} | {s:.0f} |")
    md.append(f"| all | {sum(seconds.values()):.0f} |\n")
    tmp = out_md + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(md) + "\n")
    os.replace(tmp, out_md)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        sys.exit(2)
    main(*sys.argv[1:])
