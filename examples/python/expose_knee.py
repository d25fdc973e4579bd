#!/usr/bin/python3
"""Read an atlas -> rig -> expose a target -> PNG (issue 20 item 2), all from Python:

    vtkCwModelReader (the knee sample's MRML scene) -> vtkCwRigFilter -> vtkCwExposeFilter
    (target: the anterior cruciate ligament) -> stock VTK rendering (offscreen) -> vtkPNGWriter

and vtkCwViewSelectionFilter on the same rigged model: the ranked views as a vtkTable, in the
order expose tries them: the view it chose has the rank of the number of views it tried (1
when the first view reached the goal).

Checked, not just run: the expose JSON (field data "CutawayExpose", also GetExposeJson())
names its view and says the target's visibility reached the goal, and at least one part was
cut; the PNG has the size asked for; drawn from the chosen camera with the target in a colour
no other part has, the share of the target's pixels that show (target pixels in the cut model's
picture / in a picture of the target alone) is the visibility the filter reported, and more
than the uncut model shows.

The filters' ID renders and the picture need an X display (Debian's VTK is X only): with
DISPLAY unset, xdisplay.py (next to this script) starts a private Xvfb, as
widgets/render/cwDisplay.h does for the C++ programs, and stops it at exit.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/expose_knee.py \
        [resources/knee-sample/knee-sample.mrml] [OUT.png]
"""
import json
import pathlib
import sys
import tempfile

TARGET = "Model_31_anterior_cruciate_ligament"
WIDTH, HEIGHT = 320, 240  # the filters' measuring size and the picture's
GOAL = 0.9

import xdisplay  # noqa: E402 (examples/python/xdisplay.py)

xdisplay.ensure()  # before the first render window

import cutaway  # noqa: E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401 (the render window factory)
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper,  # noqa: E402
                                         vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)

TARGET_RGB = (255, 0, 0)  # the target, unlit; the other parts are lit grey, never pure red


def parts(model):
    """(name, polydata) of each part of a model (cwModel.h: part i = partitioned dataset i)."""
    for i in range(model.GetNumberOfPartitionedDataSets()):
        name = model.GetMetaData(i).Get(vtkCompositeDataSet.NAME())
        yield name, model.GetPartitionedDataSet(i).GetPartition(0)


def draw(model, camera, png, only_target=False):
    """The model from camera (the expose JSON's camera object) into png; the target red."""
    renderer = vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    for name, mesh in parts(model):
        if mesh is None or mesh.GetNumberOfCells() == 0 or (only_target and name != TARGET):
            continue
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(mesh)
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        if name == TARGET:
            prop.SetColor(*(c / 255 for c in TARGET_RGB))
            prop.SetAmbient(1.0)
            prop.SetDiffuse(0.0)
            prop.SetSpecular(0.0)
        else:
            prop.SetColor(0.7, 0.7, 0.7)
        renderer.AddActor(actor)
    c = renderer.GetActiveCamera()
    c.SetPosition(camera["position"])
    c.SetFocalPoint(camera["focal_point"])
    c.SetViewUp(camera["view_up"])
    c.SetViewAngle(camera["view_angle"])
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(WIDTH, HEIGHT)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(str(png))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    window.Finalize()


def target_pixels(png):
    """The PNG's size and the number of its pixels in the target's colour."""
    reader = vtkPNGReader()
    reader.SetFileName(str(png))
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()  # RGB or RGBA bytes (no numpy needed)
    count = sum(1 for i in range(scalars.GetNumberOfTuples())
                if scalars.GetTuple(i)[:3] == TARGET_RGB)
    return image.GetDimensions()[:2], count


def main():
    here = pathlib.Path(__file__).resolve().parent
    mrml = sys.argv[1] if len(sys.argv) > 1 else str(
        here.parent.parent / "resources" / "knee-sample" / "knee-sample.mrml")
    scratch = tempfile.TemporaryDirectory(prefix="cutaway-expose-")  # removed at exit
    out_dir = pathlib.Path(scratch.name)
    png = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else out_dir / "expose-acl.png"

    reader = cutaway.vtkCwModelReader()
    reader.SetFileName(mrml)
    rig = cutaway.vtkCwRigFilter()
    rig.SetInputConnection(reader.GetOutputPort())
    expose = cutaway.vtkCwExposeFilter()
    expose.SetInputConnection(rig.GetOutputPort(0))
    expose.AddTarget(TARGET)
    expose.SetWidth(WIDTH)
    expose.SetHeight(HEIGHT)
    expose.SetVisibilityGoal(GOAL)
    cut = cutaway.update(expose)  # raises cutaway.CutawayError with the filters' messages

    report = json.loads(expose.GetExposeJson())
    field = cut.GetFieldData().GetAbstractArray("CutawayExpose")
    assert field is not None and json.loads(field.GetValue(0)) == report, "field data != JSON"
    view = report["view"]["name"]
    assert view, "the chosen view has no name"
    assert [v["name"] for v in report["views"] if v["chosen"]] == [view], report["views"]
    (visibility,) = [t for t in report["target_visibility"] if t["name"] == TARGET]
    assert visibility["visibility"] >= GOAL, f"target visibility {visibility} < {GOAL}"
    cut_parts = [p["name"] for p in report["parts"] if p["cut"]["open"] or p["removed"]]
    assert cut_parts, "no part was cut"
    assert TARGET not in cut_parts, "the target itself was cut"
    names = [n for n, _ in parts(cut)]
    assert names == [n for n, _ in parts(reader.GetOutput())], "the cut model lost parts"
    print(f"view '{view}': {TARGET} visibility {visibility['visibility']:.3f} "
          f"(goal {GOAL}), cut: {', '.join(cut_parts)}")

    # The picture, from the chosen camera: the target's share of its own pixels that show.
    camera = report["view"]["camera"]
    alone, uncut = out_dir / "target-alone.png", out_dir / "uncut.png"
    draw(cut, camera, png)
    draw(cut, camera, alone, only_target=True)
    draw(reader.GetOutput(), camera, uncut)
    size, shown = target_pixels(png)
    assert size == (WIDTH, HEIGHT), f"{png}: {size} is not {WIDTH}x{HEIGHT}"
    _, whole = target_pixels(alone)
    _, before = target_pixels(uncut)
    assert whole >= 200, f"the target covers only {whole} pixels at {WIDTH}x{HEIGHT}"
    share = shown / whole
    print(f"{png}: {shown} of the target's {whole} pixels show ({share:.3f}); uncut {before}")
    assert abs(share - visibility["visibility"]) < 0.1, (share, visibility)
    assert share >= GOAL - 0.1 and shown > before, (shown, before, whole)

    # View selection alone: the same ranking expose tries its views in.
    selection = cutaway.vtkCwViewSelectionFilter()
    selection.SetInputConnection(rig.GetOutputPort(0))
    selection.AddTarget(TARGET)
    selection.SetWidth(WIDTH)
    selection.SetHeight(HEIGHT)
    table = cutaway.update(selection)
    assert table.GetClassName() == "vtkTable", table.GetClassName()
    assert table.GetNumberOfRows() == len(report["views"]), table.GetNumberOfRows()
    rank = table.GetColumnByName("rank")
    name = table.GetColumnByName("name")
    ranks = {name.GetValue(r): rank.GetValue(r) for r in range(table.GetNumberOfRows())}
    first = [n for n, k in ranks.items() if k == 1]
    assert len(first) == 1, ranks
    # Expose tries the views in rank order and stops at the first that reaches the goal.
    assert ranks[view] == report["views_tried"], (ranks, view, report["views_tried"])
    print(f"view selection: rank 1 is '{first[0]}' of {table.GetNumberOfRows()} views")


if __name__ == "__main__":
    main()
