#!/usr/bin/python3
"""Bad input from Python is reported, never a crash: each case below must end in a VTK error
naming the problem (an ErrorEvent with the message; cutaway.update raises CutawayError with
it), the interpreter still running and the filter usable again with good input.

Cases: a broken mesh (every triangle degenerate), an open "cutting volume", empty inputs (no
error: empty in, empty out), a missing stroke, malformed stroke and rig JSON, unknown part
names (a rig filter's type override, a cutting volume's mapping, an inset solver's target).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/bad_input.py
"""
import json
import sys

import cutaway
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import (vtkCellArray, vtkCompositeDataSet,
                                           vtkPartitionedDataSet,
                                           vtkPartitionedDataSetCollection, vtkPolyData)
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource


class Errors:
    """Records the ErrorEvent messages of the objects it watches."""

    CallDataType = VTK_STRING

    def __init__(self, *objects):
        self.messages = []
        for o in objects:
            o.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event, message):
        self.messages.append(str(message))

    def text(self):
        return "\n".join(self.messages)


def expect_error(algorithm, *words):
    """cutaway.update must raise, naming every word."""
    try:
        cutaway.update(algorithm)
    except cutaway.CutawayError as e:
        for w in words:
            assert w in str(e), f"{algorithm.GetClassName()}: '{w}' not in: {e}"
        return str(e)
    raise AssertionError(f"{algorithm.GetClassName()} accepted bad input")


def sphere(radius=1.0):
    s = vtkSphereSource()
    s.SetRadius(radius)
    s.SetThetaResolution(24)
    s.SetPhiResolution(12)
    s.Update()
    return s.GetOutput()


def model(parts):
    """A model as the filters take it: one named partition per part."""
    collection = vtkPartitionedDataSetCollection()
    for i, (name, mesh) in enumerate(parts):
        partitioned = vtkPartitionedDataSet()
        partitioned.SetPartition(0, mesh)
        collection.SetPartitionedDataSet(i, partitioned)
        collection.GetMetaData(i).Set(vtkCompositeDataSet.NAME(), name)
    return collection


def main():
    # A broken mesh: triangles with all three corners on one point.
    broken = vtkPolyData()
    points = vtkPoints()
    points.InsertNextPoint(0, 0, 0)
    points.InsertNextPoint(1, 0, 0)
    broken.SetPoints(points)
    cells = vtkCellArray()
    cells.InsertNextCell(3, (0, 0, 0))
    cells.InsertNextCell(3, (1, 1, 1))
    broken.SetPolys(cells)
    ssd = cutaway.vtkCwSsdDescriptor()
    ssd.SetInputData(broken)
    print("broken mesh:", expect_error(ssd, "SSD descriptor", "non-zero area"))
    ssd.SetInputData(sphere())  # still usable
    assert cutaway.update(ssd).GetNumberOfColumns() == 2

    # An open surface is no cutting volume.
    plane = vtkPlaneSource()
    cut = cutaway.vtkCwCutFilter()
    cut.SetInputData(sphere())
    cut.SetCuttingVolumeConnection(plane.GetOutputPort())
    print("open volume:", expect_error(cut, "vtkCwCutFilter", "not closed"))
    # And a missing one.
    missing = cutaway.vtkCwCutFilter()
    missing.SetInputData(sphere())
    missing.SetCuttingVolumeData(vtkPolyData())
    expect_error(missing, "vtkCwCutFilter")

    # Empty inputs: empty outputs, no error.
    scissors = cutaway.vtkCwScissorCut()
    scissors.SetInputData(vtkPolyData())
    assert cutaway.update(scissors).GetNumberOfCells() == 0
    rig = cutaway.vtkCwRigFilter()
    rig.SetInputDataObject(vtkPartitionedDataSetCollection())
    cutaway.update(rig)
    # A mesh but no stroke.
    scissors.SetInputData(sphere())
    expect_error(scissors, "no stroke", "SetStroke")
    # Malformed stroke JSON: refused with the field named, the filter unchanged.
    errors = Errors(scissors)
    camera = {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0]}
    bad = {"camera": camera, "size": [640], "points": [[1, 2]], "radius": 5}
    assert not scissors.SetStrokeJson(json.dumps(bad))
    assert "size" in errors.text(), errors.text()
    del camera["position"]
    bad["size"] = [640, 480]
    assert not scissors.SetStrokeJson(json.dumps(bad))
    assert 'missing field "position"' in errors.text(), errors.text()
    assert not scissors.SetStrokeJson("not json")
    assert not scissors.HasStroke()

    # Unknown part names.
    parts = model([("femur", sphere()), ("patella", sphere(0.5))])
    rig.SetInputDataObject(parts)
    rig.SetPartType("tibia", "box")
    expect_error(rig, "tibia")
    assert "tibia" in rig.GetLastError()
    rig.RemoveAllPartTypes()
    rig.SetPartType("femur", "flute")
    expect_error(rig, "flute")
    rig.RemoveAllPartTypes()
    rigged = cutaway.update(rig)
    rig_json = rigged.GetFieldData().GetAbstractArray("CutawayRig").GetValue(0)
    assert json.loads(rig_json)["parts"], "no parts in the rig"

    volume = cutaway.vtkCwCuttingVolumeSource()
    errors = Errors(volume)
    assert not volume.SetMappingFromRigJson(rig_json, "tibia")
    assert "tibia" in errors.text() and "femur" in errors.text(), errors.text()
    assert volume.SetMappingFromRigJson(rig_json, "femur")
    assert cutaway.update(volume).GetNumberOfCells() > 0

    solver = cutaway.vtkCwInsetSolver()
    errors = Errors(solver)
    assert not solver.SetRigJson('{"version": 2, "parts": [{"name": 3}]}')
    assert errors.messages, "malformed rig JSON was not reported"
    assert solver.SetRigJson(rig_json)
    solver.SetInputDataObject(parts)
    solver.SetCamera((0, 0, 10), (0, 0, 0), (0, 1, 0), 30)
    solver.SetWidth(64)
    solver.SetHeight(64)
    solver.AddTarget("tibia")
    expect_error(solver, "tibia")
    solver.RemoveAllTargets()
    solver.AddTarget("patella")
    exposed = cutaway.update(solver)
    assert exposed.GetNumberOfPartitionedDataSets() == 2
    print("unknown part names: reported; the same filters then ran on good input")
    return 0


if __name__ == "__main__":
    sys.exit(main())
