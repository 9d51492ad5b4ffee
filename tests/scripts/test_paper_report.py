#!/usr/bin/python3
"""scripts/paper_report.py's two estimates of nu (the least-squares fit and the paper's average of
per-DE ratios) on a damage snapshot with a known displacement field. Run by ctest
(PaperReport.PoissonEstimates); needs python3-vtk9 and python3-numpy."""
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import paper_report  # noqa: E402


def write_snapshot(path, initial, displacement, radius, group):
    """A damage_NNNN.vtu as cdem writes it: points at the current centres, point data by name."""
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(initial + displacement, deep=True))
    grid.SetPoints(points)
    for name, values in (("radius", radius), ("group", group), ("displacement", displacement)):
        array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        array.SetName(name)
        grid.GetPointData().AddArray(array)
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.Write()


class PoissonEstimates(unittest.TestCase):
    def snapshot(self, nu, noise):
        rng = np.random.default_rng(7)
        n = 4000
        x = rng.uniform([0, 0, 0], [0.4, 0.2, 0.2], size=(n, 3))  # the long side (x) is the loading axis
        strain = -1e-4
        u = np.c_[strain * (x[:, 0] - 0.2), -nu * strain * (x[:, 1] - 0.1), -nu * strain * (x[:, 2] - 0.1)]
        u += 3e-7 + noise * rng.standard_normal(u.shape)  # a rigid shift, and non-affine scatter
        group = np.zeros(n)
        group[x[:, 0] < 0.02], group[x[:, 0] > 0.38] = 1, 2
        u[group > 0, 1:] = 0  # the platens move as rigid layers, without the lateral strain: left out
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder)
        write_snapshot(os.path.join(folder, "damage_0000.vtu"), x, np.zeros_like(u), np.full(n, 0.003), group)
        write_snapshot(os.path.join(folder, "damage_0001.vtu"), x, u, np.full(n, 0.003), group)
        return folder

    def test_an_affine_field_gives_its_poisson_ratio_both_ways(self):
        nu_fit, nu_average, n = paper_report.poisson_two_ways(self.snapshot(0.2, 0.0))
        self.assertAlmostEqual(nu_fit, 0.2, places=9)
        # The shift u0 is not removed in the paper's ratios: it cancels between DEs either side of
        # the centre planes, to the sampling's asymmetry.
        self.assertAlmostEqual(nu_average, 0.2, delta=0.002)
        self.assertGreater(n, 1000)
        self.assertLess(n, 4000)  # the platens and the band near the surfaces are out

    def test_the_estimates_follow_the_field_not_a_constant(self):
        nu_fit, nu_average, _ = paper_report.poisson_two_ways(self.snapshot(0.3, 1e-9))
        self.assertAlmostEqual(nu_fit, 0.3, delta=1e-3)
        self.assertAlmostEqual(nu_average, 0.3, delta=0.003)


if __name__ == "__main__":
    unittest.main()
