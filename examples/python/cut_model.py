#!/usr/bin/python3
"""Cut a whole model by ranges of its rig mappings, as `cutaway cut` does (issue 19), from Python:

    vtkCwModelReader (the knee sample) -> vtkCwRigFilter -> vtkCwCutModelFilter
    (the tibia's upper half, the popliteal artery's middle, a wedge of the fibula)

Checked, not just run: the cut parts are the ones asked for, each lost triangles and gained
caps (cells "cut_surface" = 1), the other parts are the input's meshes untouched, the output's
field data "CutawayCut" lists the cuts and keeps the input's "CutawayRig". Bad input (an unknown part, a reversed range, no rig) is a
CutawayError naming it, and the filter cuts again afterwards.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/cut_model.py
"""
import json
import pathlib

import cutaway
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

KNEE = (pathlib.Path(__file__).resolve().parent.parent.parent / "resources" / "knee-sample"
        / "knee-sample.mrml")
CUTS = {"Model_96_tibia": (0.5, 1.0), "Model_71_popliteal_artery": (0.3, 0.6),
        "Model_97_fibula": (0.1, 0.9, 0.2, 0.7, 0.0, 1.0)}


def parts(model):
    for i in range(model.GetNumberOfPartitionedDataSets()):
        yield (model.GetMetaData(i).Get(vtkCompositeDataSet.NAME()),
               model.GetPartitionedDataSet(i).GetPartition(0))


def caps(mesh):
    flags = mesh.GetCellData().GetArray("cut_surface")
    return sum(1 for c in range(mesh.GetNumberOfCells()) if flags and flags.GetTuple1(c) == 1)


def expect_error(algorithm, *words):
    try:
        cutaway.update(algorithm)
    except cutaway.CutawayError as e:
        for w in words:
            assert w in str(e), f"'{w}' not in: {e}"
        print(f"  {e}")
        return
    raise AssertionError("the cut accepted bad input")


def main():
    reader = cutaway.vtkCwModelReader()
    reader.SetFileName(str(KNEE))
    rigging = cutaway.vtkCwRigFilter()
    rigging.SetInputConnection(reader.GetOutputPort())
    cut = cutaway.vtkCwCutModelFilter()
    cut.SetInputConnection(rigging.GetOutputPort(0))
    for part, r in CUTS.items():
        cut.AddCut(part, *r)
    cut.InteractiveOn()  # the capped convex clipping: a fraction of a second
    out = cutaway.update(cut)
    model = rigging.GetOutputDataObject(0)

    report = json.loads(out.GetFieldData().GetAbstractArray("CutawayCut").GetValue(0))
    assert sorted(report["cut"]) == sorted(CUTS), report
    assert report["removed"] == [], report
    before = dict(parts(model))
    after = dict(parts(out))
    assert list(after) == list(before), "the same parts, in order"
    for name, mesh in after.items():
        if name in CUTS:
            assert caps(mesh) > 0, f"{name}: no caps"
            assert mesh.GetNumberOfCells() != before[name].GetNumberOfCells(), name
        else:
            assert mesh.GetNumberOfPoints() == before[name].GetNumberOfPoints(), name
            assert caps(mesh) == 0, name
    rig = json.loads(out.GetFieldData().GetAbstractArray("CutawayRig").GetValue(0))
    tibia = next(p for p in rig["parts"] if p["name"] == "Model_96_tibia")
    assert tibia["type"] == "box", tibia["type"]
    print(f"cut {len(CUTS)} parts of {len(after)}: "
          + ", ".join(f"{n} {before[n].GetNumberOfCells()} -> {after[n].GetNumberOfCells()} "
                      f"cells ({caps(after[n])} caps)" for n in CUTS))

    bad = cutaway.vtkCwCutModelFilter()
    bad.SetInputConnection(rigging.GetOutputPort(0))
    bad.AddCut("Model_0_no_such_part", 0.0, 0.5)
    expect_error(bad, "Model_0_no_such_part")
    bad.RemoveAllCuts()
    bad.AddCut("Model_96_tibia", 0.8, 0.2)
    expect_error(bad, "Model_96_tibia", "u range")
    norig = cutaway.vtkCwCutModelFilter()
    norig.SetInputConnection(reader.GetOutputPort())
    norig.AddCut("Model_96_tibia", 0.5, 1.0)
    expect_error(norig, "no rig")
    norig.SetRigJson(json.dumps(rig))
    norig.InteractiveOn()
    again = cutaway.update(norig)
    assert caps(dict(parts(again))["Model_96_tibia"]) > 0
    print("bad input: errors named, the filter usable again")


if __name__ == "__main__":
    main()
