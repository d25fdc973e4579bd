#!/usr/bin/python3
"""Search by example with the SSD descriptor (Funkhouser et al. 2004, sections 5 and 7.2): a
small database of stock VTK shapes (sphere, box, cone, cylinder, torus, each a
vtkCwSsdDescriptor table), queried with a rotated, scaled, slightly dented box. Descriptors
are normalized for position, scale and orientation, so the box must come first.

Checks: the ranking's first hit is the box; the box's distance to itself is ~0 and below every
other; a query's ranking is returned as a vtkTable (name, distance), best first.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/shape_search.py
"""
import sys

import cutaway
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import (vtkConeSource, vtkCubeSource, vtkCylinderSource,
                                          vtkParametricFunctionSource, vtkSphereSource)
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus

GRID = 32


def surface(source):
    """Merged points, triangles: what the descriptor rasterizes."""
    clean = vtkCleanPolyData()
    clean.SetInputConnection(source.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(clean.GetOutputPort())
    return triangles


def descriptor(algorithm):
    ssd = cutaway.vtkCwSsdDescriptor()
    ssd.SetGridSize(GRID)
    ssd.SetTwiceRmsRadius(GRID / 2)
    ssd.SetInputConnection(algorithm.GetOutputPort())
    table = vtkTable()
    table.DeepCopy(cutaway.update(ssd))
    return table


def database():
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(32)
    sphere.SetPhiResolution(16)
    box = vtkCubeSource()
    box.SetXLength(1.0)
    box.SetYLength(2.0)
    box.SetZLength(3.5)
    cone = vtkConeSource()
    cone.SetResolution(32)
    cylinder = vtkCylinderSource()
    cylinder.SetResolution(32)
    cylinder.SetHeight(3.0)
    torus = vtkParametricFunctionSource()
    torus.SetParametricFunction(vtkParametricTorus())
    return {"sphere": sphere, "box": box, "cone": cone, "cylinder": cylinder, "torus": torus}


def rank(query, shapes, ssd=cutaway.vtkCwSsdDescriptor()):
    """The database by distance to the query, best first, as a vtkTable (name, distance)."""
    pairs = sorted((ssd.ComputeDistance(query, table), name) for name, table in shapes.items())
    names = vtkStringArray()
    names.SetName("name")
    distances = vtkDoubleArray()
    distances.SetName("distance")
    for d, name in pairs:
        assert d >= 0, f"ComputeDistance failed for {name}"
        names.InsertNextValue(name)
        distances.InsertNextValue(d)
    ranking = vtkTable()
    ranking.AddColumn(names)
    ranking.AddColumn(distances)
    return ranking


def main():
    sources = database()
    shapes = {name: descriptor(surface(s)) for name, s in sources.items()}

    # The query: the box, turned, grown, with one corner pushed in.
    pose = vtkTransform()
    pose.RotateWXYZ(50, 0.3, 1.0, 0.2)
    pose.Scale(1.7, 1.7, 1.7)
    box = surface(sources["box"])  # held: a VTK output port does not keep its producer alive
    moved = vtkTransformPolyDataFilter()
    moved.SetInputConnection(box.GetOutputPort())
    moved.SetTransform(pose)
    moved.Update()
    dented = moved.GetOutput()
    dented.GetPoints().SetPoint(0, [0.9 * x for x in dented.GetPoint(0)])
    query = cutaway.vtkCwSsdDescriptor()
    query.SetGridSize(GRID)
    query.SetTwiceRmsRadius(GRID / 2)
    query.SetInputData(dented)
    query_table = vtkTable()
    query_table.DeepCopy(cutaway.update(query))

    ranking = rank(query_table, shapes)
    order = [ranking.GetValue(i, 0).ToString() for i in range(ranking.GetNumberOfRows())]
    values = [ranking.GetValue(i, 1).ToDouble() for i in range(ranking.GetNumberOfRows())]
    print("ranking:", ", ".join(f"{n} {d:.4f}" for n, d in zip(order, values)))
    assert order[0] == "box", f"first hit {order[0]}, not the box"
    assert values == sorted(values)

    ssd = cutaway.vtkCwSsdDescriptor()
    self_distance = ssd.ComputeDistance(shapes["box"], shapes["box"])
    others = [ssd.ComputeDistance(shapes["box"], t) for n, t in shapes.items() if n != "box"]
    print(f"box to itself {self_distance:.6f}, to the others at least {min(others):.4f}")
    assert 0 <= self_distance < 0.1 * min(others)
    return 0


if __name__ == "__main__":
    sys.exit(main())
