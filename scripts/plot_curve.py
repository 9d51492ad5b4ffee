#!/usr/bin/python3
"""Stress-strain plot of cdem curve files (docs/design.md "Output files": <test>/curve.csv).

    /usr/bin/python3 scripts/plot_curve.py [--overlay] [--title TEXT] OUT.png CURVE.csv [LABEL] [CURVE2.csv LABEL2 ...]

Each curve.csv has the header time,strain_axial,strain_lateral,stress_axial,kinetic_energy,broken_links
(SI: strain, Pa). The plot shows stress in MPa against axial strain in 1e-3 (solid) and against
lateral strain (dashed, same colour, on the negative side), marks each peak and puts the peak values
in the title. Strains are drawn in the test's own direction: both are negated when the axial strain
at the peak is negative (a compression curve with tension-positive strains), so the axial branch is
on the positive side whatever the sign convention of the file. A LABEL is any argument that does not
end in .csv; without one the curve is named after its folder (compression/curve.csv -> compression).
--overlay (many curves, as `cdem sweep` draws them): the legend names the axial curves only, and the
peaks are marked without their values; --title replaces the title of peak values. The PNG is written atomically (OUT.png.tmp, then renamed). Needs only numpy and matplotlib (Debian:
python3-numpy, python3-matplotlib); any error is one line on stderr and exit status 1.
"""
import csv
import os
import sys

COLUMNS = ("time", "strain_axial", "strain_lateral", "stress_axial", "kinetic_energy", "broken_links")


class CurveError(Exception):
    pass


USAGE = "usage: plot_curve.py [--overlay] [--title TEXT] OUT.png CURVE.csv [LABEL] [CURVE2.csv LABEL2 ...]"


def parse_arguments(argv):
    """Options, OUT.png, then (csv, label) pairs; a label is optional after each csv."""
    argv, options = list(argv), {"overlay": False, "title": None}
    while argv and argv[0] in ("--overlay", "--title"):
        flag = argv.pop(0)
        if flag == "--overlay":
            options["overlay"] = True
        elif not argv:
            raise CurveError("--title needs a text; " + USAGE)
        else:
            options["title"] = argv.pop(0)
    if len(argv) < 2:
        raise CurveError(USAGE)
    out, rest, curves = argv[0], argv[1:], []
    while rest:
        path = rest.pop(0)
        label = rest.pop(0) if rest and not rest[0].lower().endswith(".csv") else ""
        curves.append((path, label or os.path.basename(os.path.dirname(os.path.abspath(path))) or path))
    return out, curves, options


def read_curve(path):
    """The columns of one curve.csv as float lists; CurveError naming the file and line otherwise."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise CurveError(f"cannot read {path}: {e.strerror}")
    if not rows:
        raise CurveError(f"{path}: empty file, expected the header {','.join(COLUMNS)}")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in COLUMNS if name not in header]
    if missing:
        raise CurveError(f"{path}:1: header lacks {','.join(missing)}; expected {','.join(COLUMNS)}")
    columns = {name: [] for name in COLUMNS}
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise CurveError(f"{path}:{line}: {len(row)} fields, expected {len(header)}")
        for name in COLUMNS:
            value = row[header.index(name)]
            try:
                columns[name].append(float(value))
            except ValueError:
                raise CurveError(f"{path}:{line}: {name} = '{value}' is not a number")
    if not columns["stress_axial"]:
        raise CurveError(f"{path}: no data rows after the header")
    return columns


def main(argv):
    out, curves, options = parse_arguments(argv)
    overlay = options["overlay"]
    data = [(read_curve(path), label) for path, label in curves]  # every file checked before plotting
    try:
        import matplotlib
        matplotlib.use("Agg")  # no display: the plot is a file
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as e:
        raise CurveError(f"{e.name or 'matplotlib'} is missing for {sys.executable} "
                         "(apt-get install python3-matplotlib python3-numpy)")

    fig, ax = plt.subplots(figsize=(7, 5), dpi=120)
    peaks = []
    for k, (c, label) in enumerate(data):
        stress = np.asarray(c["stress_axial"]) / 1e6
        peak = int(np.argmax(np.abs(stress)))
        axial, lateral = np.asarray(c["strain_axial"]) * 1e3, np.asarray(c["strain_lateral"]) * 1e3
        if axial[peak] < 0:
            axial, lateral = -axial, -lateral
        colour = f"C{k}"
        ax.plot(axial, stress, "-", color=colour, label=label if overlay else f"{label}: axial")
        ax.plot(lateral, stress, "--", color=colour, label="_nolegend_" if overlay else f"{label}: lateral")
        ax.plot([axial[peak]], [stress[peak]], "o", color=colour)
        if not overlay:
            ax.annotate(f"{stress[peak]:.3g} MPa", (axial[peak], stress[peak]), textcoords="offset points",
                        xytext=(5, 5), color=colour)
        peaks.append(f"{label} {stress[peak]:.3g} MPa at {axial[peak]:.3g}e-3")
    ax.axvline(0, color="0.6", linewidth=0.8)
    ax.set_xlabel("strain (1e-3): axial > 0, lateral dashed")
    ax.set_ylabel("axial stress (MPa)")
    ax.set_title(options["title"] or "peak: " + "; ".join(peaks), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()

    tmp = out + ".tmp"
    try:
        fig.savefig(tmp, format="png")
        os.replace(tmp, out)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise CurveError(f"cannot write {out}: {e.strerror}")
    finally:
        plt.close(fig)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except CurveError as e:
        print(f"plot_curve: {e}", file=sys.stderr)
        sys.exit(1)
