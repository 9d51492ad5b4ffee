#!/usr/bin/python3
"""The identification of alpha, beta, gamma (the paper's Fig. 8): nu and E / E0 against Ks/Kn, the
points of the elastic tests and the curves of Eq. 2's fit, nu = (1 - k) / (alpha + k) and
E / E_input = (beta + gamma k) / (alpha + k); E0 is E at the largest k.

    /usr/bin/python3 scripts/plot_elastic_fit.py calibration.json OUT.png

Reads calibration.json's "elastic_fit" (cdem calibrate). Needs numpy and matplotlib.
"""
import json
import os
import sys


def plot(kappa, modulus_ratio, nu, fit, out, reference=None):
    """kappa, E / E_input and nu of the tests; fit and reference: (alpha, beta, gamma, label)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    k = np.linspace(0, 1, 101)
    e0 = modulus_ratio[int(np.argmax(kappa))]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(kappa, nu, "o", label="tests")
    ax[1].plot(kappa, np.asarray(modulus_ratio) / e0, "o", label="tests")
    for (alpha, beta, gamma, label), style in ((fit, "-"), (reference, "--")) if reference else ((fit, "-"),):
        ax[0].plot(k, (1 - k) / (alpha + k), style, label=f"{label}: α = {alpha:.4g}")
        e = (beta + gamma * k) / (alpha + k)
        ax[1].plot(k, e / e[-1], style, label=f"{label}: β = {beta:.4g}, γ = {gamma:.4g}")
    ax[0].set_ylabel("ν")
    ax[1].set_ylabel("E / E0 (E0 at Ks = Kn)")
    for a in ax:
        a.set_xlabel("Ks / Kn")
        a.grid(True, alpha=0.3)
        a.legend()
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)
    plt.close(fig)


def main(calibration, out):
    with open(calibration) as f:
        fit = json.load(f)["elastic_fit"]
    pts = fit["points"]
    plot([p["stiffness_ratio"] for p in pts], [p["modulus_ratio"] for p in pts], [p["poisson_ratio"] for p in pts],
         (fit["alpha"], fit["beta"], fit["gamma"], "fit"), out)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print("usage: plot_elastic_fit.py calibration.json OUT.png", file=sys.stderr)
        sys.exit(2)
    try:
        main(*sys.argv[1:])
    except (OSError, KeyError, ValueError) as e:
        print(f"plot_elastic_fit: {e}", file=sys.stderr)
        sys.exit(1)
