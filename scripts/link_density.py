#!/usr/bin/env python3
"""The link volume density of packings, against their measured Young's moduli (docs/physics-notes.md
"Why E scatters between seeds").

    /usr/bin/python3 scripts/link_density.py [--axis x] PACKING_DIR[=E] ...

PACKING_DIR is a `cdem pack` output (packing.vtu, packing_report.json); E, optional, is the modulus
measured on that packing. For each packing it prints the link volume density
phi_L = sum over links of S_int D_init / V (S_int = pi min(Ra, Rb)^2, MODEL.md Eq. 2; V the box of the
DE centres' extent plus radii, dimensionless) and its axial part sum S_int D_init n_x^2 / V over the
links between two specimen DEs (group 0). With moduli given, it prints the correlation of E with
each and the coefficient of variation of E before and after dividing by each (normalised to the mean).
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def densities(folder, axis):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(f"{folder}/packing.vtu")
    reader.Update()
    grid = reader.GetOutput()
    centre = vtk_to_numpy(grid.GetPoints().GetData())
    radius = vtk_to_numpy(grid.GetPointData().GetArray("radius"))
    group = vtk_to_numpy(grid.GetPointData().GetArray("group"))
    cells = grid.GetCells()
    conn, off = vtk_to_numpy(cells.GetConnectivityArray()), vtk_to_numpy(cells.GetOffsetsArray())
    lines = np.array([conn[off[c]:off[c + 1]] for c in range(grid.GetNumberOfCells()) if grid.GetCellType(c) == 3])
    a, b = lines[:, 0], lines[:, 1]
    d = centre[b] - centre[a]
    length = np.linalg.norm(d, axis=1)
    area = np.pi * np.minimum(radius[a], radius[b]) ** 2
    low = (centre - radius[:, None]).min(axis=0)
    high = (centre + radius[:, None]).max(axis=0)
    volume = float(np.prod(high - low))
    specimen = (group[a] == 0) & (group[b] == 0)
    n_axis = d[:, axis] / length
    return {"particles": len(centre), "links": len(a), "phi": float((area * length).sum() / volume),
            "phi_axial": float((area * length * n_axis ** 2)[specimen].sum() / volume)}


def main(argv):
    axis = 0
    if len(argv) >= 2 and argv[0] == "--axis":
        axis = "xyz".index(argv[1])
        argv = argv[2:]
    if not argv:
        sys.exit(__doc__)
    rows = []
    for arg in argv:
        folder, _, modulus = arg.partition("=")
        row = densities(folder, axis)
        row["E"] = float(modulus) if modulus else None
        rows.append(row)
        print(f"{folder}: {row['particles']} DEs, {row['links']} links, phi_L {row['phi']:.5f}, "
              f"axial {row['phi_axial']:.5f}" + (f", E {row['E']:g}" if modulus else ""))
    moduli = np.array([r["E"] for r in rows if r["E"] is not None])
    if len(moduli) == len(rows) and len(rows) >= 3:
        cv = lambda v: v.std(ddof=1) / v.mean()
        print(f"E: cv {100 * cv(moduli):.2f} %")
        for key in ("phi", "phi_axial"):
            m = np.array([r[key] for r in rows])
            scaled = moduli * m.mean() / m
            print(f"{key}: cv {100 * cv(m):.2f} %, correlation with E {np.corrcoef(moduli, m)[0, 1]:.3f}, "
                  f"E / {key} cv {100 * cv(scaled):.2f} %")


if __name__ == "__main__":
    main(sys.argv[1:])
