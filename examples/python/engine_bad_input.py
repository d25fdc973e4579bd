#!/usr/bin/python3
"""Bad input to the reader and the expose session's filters, from Python: each case must end
in a VTK error naming the file, part or problem (cutaway.update raises CutawayError with it;
GetLastError() keeps it), the interpreter still running and the same filter usable again.

Cases: vtkCwModelReader with a missing file, a broken file and no file name;
vtkCwExposeFilter and vtkCwViewSelectionFilter with an unknown target, no target, malformed rig
JSON, a rig of another model, and RenderedMeasurement with no X display to be had (VTK's render
window would abort the process; the filters say so instead). Then a good run of each: a core
inside a closed shell, exposed (the shell cut, the core seen).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/engine_bad_input.py
"""
import json
import os
import pathlib
import sys
import tempfile

import cutaway
from vtkmodules.vtkCommonDataModel import (vtkCompositeDataSet, vtkPartitionedDataSet,
                                           vtkPartitionedDataSetCollection)
from vtkmodules.vtkFiltersSources import vtkSphereSource

KNEE = pathlib.Path(__file__).resolve().parent.parent.parent / "resources" / "knee-sample"


def expect_error(algorithm, *words):
    """cutaway.update must raise, naming every word; GetLastError() says the same."""
    try:
        cutaway.update(algorithm)
    except cutaway.CutawayError as e:
        for w in words:
            assert w in str(e), f"{algorithm.GetClassName()}: '{w}' not in: {e}"
            assert w in algorithm.GetLastError(), algorithm.GetLastError()
        print(f"  {e}")
        return str(e)
    raise AssertionError(f"{algorithm.GetClassName()} accepted bad input")


def sphere(radius):
    s = vtkSphereSource()
    s.SetRadius(radius)
    s.SetThetaResolution(32)
    s.SetPhiResolution(16)
    s.Update()
    return s.GetOutput()


def core_in_shell():
    """The model: a sphere "core" (r 0.5) inside a closed sphere "shell" (r 1)."""
    model = vtkPartitionedDataSetCollection()
    for i, (name, mesh) in enumerate([("shell", sphere(1.0)), ("core", sphere(0.5))]):
        part = vtkPartitionedDataSet()
        part.SetPartition(0, mesh)
        model.SetPartitionedDataSet(i, part)
        model.GetMetaData(i).Set(vtkCompositeDataSet.NAME(), name)
    return model


def reader_cases():
    reader = cutaway.vtkCwModelReader()
    missing = str(KNEE / "no-such-atlas.mrml")
    reader.SetFileName(missing)
    expect_error(reader, missing)
    assert reader.GetOutput().GetNumberOfPartitionedDataSets() == 0

    with tempfile.TemporaryDirectory(prefix="cutaway-bad-") as folder:
        broken = pathlib.Path(folder) / "broken.stl"
        broken.write_bytes(b"solid nothing\n  facet normal 0 0 1\n    outer loop\n")
        reader.SetFileName(str(broken))
        expect_error(reader, str(broken))

    unnamed = cutaway.vtkCwModelReader()
    expect_error(unnamed, "file")

    reader.SetFileName(str(KNEE / "knee-sample.mrml"))
    model = cutaway.update(reader)
    assert model.GetNumberOfPartitionedDataSets() > 10, model.GetNumberOfPartitionedDataSets()
    print(f"reader: errors named the files; then read {model.GetNumberOfPartitionedDataSets()}"
          " parts of the knee sample")


def no_display_error(algorithm):
    """RenderedMeasurement where no X server answers and no Xvfb can be found: an error."""
    saved = {k: os.environ.get(k) for k in ("DISPLAY", "PATH")}
    os.environ["DISPLAY"] = ":4711"  # answers nobody; EnsureDisplay then looks for Xvfb
    os.environ["PATH"] = "/nonexistent"
    algorithm.RenderedMeasurementOn()
    try:
        expect_error(algorithm, "X display")
    finally:
        algorithm.RenderedMeasurementOff()
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def engine_cases(rigged):
    rig_json = cutaway.update(rigged).GetFieldData().GetAbstractArray("CutawayRig").GetValue(0)
    assert '"core"' in rig_json, rig_json[:200]
    for cls in (cutaway.vtkCwExposeFilter, cutaway.vtkCwViewSelectionFilter):
        f = cls()
        f.SetInputConnection(rigged.GetOutputPort(0))
        f.SetWidth(96)
        f.SetHeight(96)
        print(f"{f.GetClassName()}:")
        f.AddTarget("tibia")
        expect_error(f, "tibia")
        f.RemoveAllTargets()
        expect_error(f, "no targets")
        f.AddTarget("core")
        f.SetRigJson("{ not json")
        expect_error(f, "rig")
        f.SetRigJson(rig_json.replace('"core"', '"femur"'))  # a rig of another model
        expect_error(f, "femur")
        f.SetRigJson(None)  # back to the rig in the input's field data
        no_display_error(f)
        out = cutaway.update(f)  # the same filter, now on good input
        if cls is cutaway.vtkCwExposeFilter:
            report = json.loads(f.GetExposeJson())
            (core,) = report["target_visibility"]
            assert core["name"] == "core" and core["visibility"] >= f.GetVisibilityGoal(), core
            shell = [p for p in report["parts"] if p["name"] == "shell"][0]
            assert shell["cut"]["open"] or shell["removed"], shell
            print(f"  then: core visibility {core['visibility']:.3f}, the shell cut")
        else:
            assert out.GetNumberOfRows() > 0 and out.GetColumnByName("rank") is not None
            print(f"  then: {out.GetNumberOfRows()} views ranked")


def main():
    reader_cases()
    rigged = cutaway.vtkCwRigFilter()
    rigged.SetInputDataObject(core_in_shell())
    engine_cases(rigged)
    return 0


if __name__ == "__main__":
    sys.exit(main())
