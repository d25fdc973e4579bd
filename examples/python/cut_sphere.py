#!/usr/bin/python3
"""A pipeline of stock VTK filters and Cutaway's: a sphere, smoothed (vtkWindowedSincPolyData-
Filter), cut by a box with vtkCwCutFilter (exact, capped), given normals (vtkPolyDataNormals).

Checks: the cut half of a unit sphere has the hemisphere's volume 2/3 pi (vtkMassProperties),
half the smoothed sphere's own volume (it is symmetric about the cut plane), and no open edge
(the exact cut caps the part).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/cut_sphere.py
"""
import math
import sys

import cutaway
from vtkmodules.vtkFiltersCore import (vtkCleanPolyData, vtkFeatureEdges, vtkMassProperties,
                                       vtkPolyDataNormals, vtkTriangleFilter,
                                       vtkWindowedSincPolyDataFilter)
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource


def volume(algorithm):
    mass = vtkMassProperties()
    mass.SetInputConnection(algorithm.GetOutputPort())
    mass.Update()
    return mass.GetVolume()


def main():
    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(96)
    sphere.SetPhiResolution(64)
    smooth = vtkWindowedSincPolyDataFilter()
    smooth.SetInputConnection(sphere.GetOutputPort())
    smooth.SetNumberOfIterations(10)
    smooth.SetPassBand(0.1)

    # The cutting volume: a closed, outward box over x > 0 (points merged, triangles).
    box = vtkCubeSource()
    box.SetBounds(0.0, 2.0, -2.0, 2.0, -2.0, 2.0)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(box.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())

    cut = cutaway.vtkCwCutFilter()
    cut.SetInputConnection(smooth.GetOutputPort())
    cut.SetCuttingVolumeConnection(triangles.GetOutputPort())
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(cut.GetOutputPort())
    normals.SplittingOff()
    result = cutaway.update(normals)

    whole = volume(smooth)
    half = volume(normals)
    hemisphere = 2.0 / 3.0 * math.pi
    print(f"smoothed sphere {whole:.5f}, cut part {half:.5f}, hemisphere {hemisphere:.5f}")
    assert abs(half - 0.5 * whole) < 0.002 * whole, "the cut is not half the symmetric sphere"
    assert abs(half - hemisphere) < 0.01 * hemisphere, "the cut part is not a hemisphere"
    bounds = result.GetBounds()
    assert bounds[1] < 1e-6 and bounds[0] < -0.99, f"the part kept x > 0: bounds {bounds}"
    assert result.GetPointData().GetNormals() is not None, "vtkPolyDataNormals gave no normals"
    edges = vtkFeatureEdges()
    edges.SetInputData(result)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    assert edges.GetOutput().GetNumberOfCells() == 0, "the cut part has open or non-manifold edges"
    return 0


if __name__ == "__main__":
    sys.exit(main())
