#!/usr/bin/python3
"""scripts/paper_report.py's two estimates of nu (the least-squares fit and the paper's average of
per-DE ratios) on a damage snapshot with a known displacement field. Run by ctest
(PaperReport.PoissonEstimates); needs python3-vtk9, python3-numpy and python3-matplotlib (which the
report imports)."""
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
    size = np.array([0.2, 0.4, 0.3])  # loaded along x, which is not the longest side
    radius = 0.003

    def snapshot(self, nu, noise, shift=0.0):
        rng = np.random.default_rng(7)
        n = 6000
        x = rng.uniform([0, 0, 0], self.size, size=(n, 3))
        centre, strain = self.size / 2, -1e-4
        u = np.c_[strain * (x[:, 0] - centre[0]), -nu * strain * (x[:, 1] - centre[1]),
                  -nu * strain * (x[:, 2] - centre[2])]
        u += shift + noise * rng.standard_normal(u.shape)  # a rigid shift, and non-affine scatter
        group = np.zeros(n)
        group[x[:, 0] < 0.02], group[x[:, 0] > self.size[0] - 0.02] = 1, 2
        u[group > 0, 1:] = 0  # the platens move as rigid layers, without the lateral strain: left out
        band = np.any((x < 2 * self.radius) | (x > self.size - 2 * self.radius), axis=1)
        u[band & (group == 0), 1:] *= 3  # a loose surface band bulges: left out too
        folder = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, folder)
        write_snapshot(os.path.join(folder, "damage_0000.vtu"), x, np.zeros_like(u), np.full(n, self.radius), group)
        write_snapshot(os.path.join(folder, "damage_0001.vtu"), x, u, np.full(n, self.radius), group)
        return folder

    def test_an_affine_field_gives_its_poisson_ratio_both_ways(self):
        nu_fit, nu_average, n = paper_report.poisson_two_ways(self.snapshot(0.2, 0.0))
        self.assertAlmostEqual(nu_fit, 0.2, places=9)
        self.assertAlmostEqual(nu_average, 0.2, delta=1e-5)  # the snapshot's centres are written to 1e-9 m
        self.assertGreater(n, 3000)
        self.assertLess(n, 6000)  # the platens and the band near the surfaces are out

    def test_the_estimates_follow_the_field_through_scatter_and_a_shift(self):
        # 1 % scatter on the displacements, and a rigid shift: the fit removes the shift, the paper's
        # ratios do not (it cancels between DEs either side of the centre planes, to the sampling's
        # asymmetry). Measured errors 1.3e-4 and 5.7e-4.
        nu_fit, nu_average, _ = paper_report.poisson_two_ways(self.snapshot(0.3, 1e-7, shift=3e-7))
        self.assertAlmostEqual(nu_fit, 0.3, delta=5e-4)
        self.assertAlmostEqual(nu_average, 0.3, delta=2e-3)

    def test_no_axial_strain_is_refused(self):
        folder = self.snapshot(0.2, 0.0)
        x = np.random.default_rng(1).uniform([0, 0, 0], self.size, size=(100, 3))
        write_snapshot(os.path.join(folder, "damage_0001.vtu"), x, np.zeros_like(x), np.full(100, self.radius),
                       np.zeros(100))
        with self.assertRaises(ValueError):
            paper_report.poisson_two_ways(folder)


if __name__ == "__main__":
    unittest.main()
