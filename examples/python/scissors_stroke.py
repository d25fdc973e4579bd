#!/usr/bin/python3
"""Intelligent scissors (Funkhouser et al. 2004, section 4) from Python: two overlapping unit
spheres (centres 0.7 either side of the origin along their axis, tilted) are split along the
crease where they meet by one sloppy paint stroke drawn over the crease, given as stroke JSON
(the camera it was drawn with, the viewport, the centreline in pixels, the radius).

Checks: two parts; every triangle well away from the crease is in the part of its own sphere;
the cut contour runs on the crease (within a few percent of its radius).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/scissors_stroke.py
"""
import json
import math
import sys

import cutaway
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform

C = 0.7  # sphere centres at +-C on the axis
WIDTH, HEIGHT, DISTANCE, VIEW_ANGLE = 640, 480, 5.0, 30.0


def two_spheres(steps=40, segments=96):
    """The union's surface as a surface of revolution about x (a profile from the -x pole
    over the crease to the +x pole)."""
    crease = math.acos(-C)
    profile = [(-C - math.cos(crease * i / steps), math.sin(crease * i / steps))
               for i in range(steps + 1)]
    profile += [(C + math.cos(crease * i / steps), math.sin(crease * i / steps))
                for i in range(steps - 1, -1, -1)]
    points = vtkPoints()
    points.InsertNextPoint(profile[0][0], 0, 0)
    for x, r in profile[1:-1]:
        for j in range(segments):
            a = 2 * math.pi * j / segments
            points.InsertNextPoint(x, r * math.cos(a), r * math.sin(a))
    south = points.InsertNextPoint(profile[-1][0], 0, 0)
    rings = len(profile) - 2

    def pid(ring, j):
        return 1 + (ring - 1) * segments + j % segments

    polys = vtkCellArray()
    for j in range(segments):
        polys.InsertNextCell(3, (0, pid(1, j + 1), pid(1, j)))
        polys.InsertNextCell(3, (south, pid(rings, j), pid(rings, j + 1)))
    for i in range(1, rings):
        for j in range(segments):
            a, b = pid(i, j), pid(i, j + 1)
            c, d = pid(i + 1, j + 1), pid(i + 1, j)
            polys.InsertNextCell(3, (a, b, c))
            polys.InsertNextCell(3, (a, c, d))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    return mesh


def project(p):
    """Pixel coordinates (origin top-left, y down) of p seen from (0, 0, DISTANCE)."""
    depth = DISTANCE - p[2]
    tan_half = math.tan(math.radians(VIEW_ANGLE) / 2)
    ndc_x = p[0] / (depth * tan_half * WIDTH / HEIGHT)
    ndc_y = p[1] / (depth * tan_half)
    return [(ndc_x + 1) * 0.5 * WIDTH, (1 - ndc_y) * 0.5 * HEIGHT]


def main():
    tilt = vtkTransform()  # not axis-aligned: the crease is no special line of the view
    tilt.RotateY(math.degrees(0.25))
    tilt.RotateZ(math.degrees(0.35))
    mesh = two_spheres()
    points = mesh.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        points.SetPoint(i, tilt.TransformPoint(points.GetPoint(i)))
    axis = tilt.TransformVector(1, 0, 0)

    # The front half of the crease circle, top to bottom on screen, drawn 5 px off to one side
    # with a 3 px wobble: a sloppy hand.
    r = math.sqrt(1 - C * C)
    crease = [tilt.TransformPoint(0, r * math.cos(t), r * math.sin(t))
              for t in (2 * math.pi * i / 400 for i in range(400))]
    front = sorted((p for p in crease if p[2] > 0.35 * r), key=lambda p: -p[1])
    pixels = [project(p) for p in front]
    stroke_points = []
    for i, (x, y) in enumerate(pixels):
        ax, ay = pixels[max(i - 1, 0)]
        bx, by = pixels[min(i + 1, len(pixels) - 1)]
        n = math.hypot(bx - ax, by - ay)
        side = 5 + 3 * math.sin(7.0 * i / len(pixels) * math.pi)
        stroke_points.append([x - (by - ay) / n * side, y + (bx - ax) / n * side])
    stroke = {"camera": {"position": [0, 0, DISTANCE], "focal_point": [0, 0, 0],
                         "view_up": [0, 1, 0], "view_angle": VIEW_ANGLE},
              "size": [WIDTH, HEIGHT], "points": stroke_points, "radius": 15}

    scissors = cutaway.vtkCwScissorCut()
    scissors.SetInputData(mesh)
    assert scissors.SetStrokeJson(json.dumps(stroke)), "the stroke JSON was refused"
    labelled = cutaway.update(scissors)
    assert scissors.GetNumberOfParts() == 2, f"{scissors.GetNumberOfParts()} parts, not 2"

    # Every triangle clearly on one sphere (centroid more than 0.1 from the crease plane) is in
    # the part of that sphere.
    part = labelled.GetCellData().GetArray("part")
    sides = {}
    wrong = counted = 0
    for c in range(labelled.GetNumberOfCells()):
        ids = labelled.GetCell(c).GetPointIds()
        centroid = [sum(labelled.GetPoint(ids.GetId(k))[d] for k in range(3)) / 3 for d in range(3)]
        s = sum(centroid[d] * axis[d] for d in range(3))
        if abs(s) < 0.1:
            continue
        counted += 1
        label = int(part.GetValue(c))
        wrong += sides.setdefault(s > 0, label) != label
    assert counted > 0.8 * labelled.GetNumberOfCells() and len(sides) == 2
    assert sides[True] != sides[False], "both spheres in one part"
    assert wrong == 0, f"{wrong} of {counted} triangles in the other sphere's part"

    contour = scissors.GetContourOutput()
    assert contour.GetNumberOfLines() == 1, "not one closed contour"
    worst = max(abs(sum(contour.GetPoint(i)[d] * axis[d] for d in range(3)))
                for i in range(contour.GetNumberOfPoints()))
    print(f"2 parts, contour of {contour.GetNumberOfPoints()} points, "
          f"at most {worst:.4f} from the crease plane")
    assert worst < 0.05 * r, "the contour leaves the crease"
    return 0


if __name__ == "__main__":
    sys.exit(main())
