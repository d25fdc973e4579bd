#!/usr/bin/python3
"""Optimal alignment (Funkhouser et al. 2004, section 6.1) from Python: a bumpy sphere (no
symmetry) is moved by a known rotation and translation (vtkTransformPolyDataFilter);
vtkCwOptimalAligner finds the transform back and returns it as a vtkMatrix4x4.

Checks: the recovered rotation is within 3 degrees of the true one, the translation within 2%
of the radius, and the moved source lies on the target.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/align_rotation.py
"""
import math
import sys

import cutaway
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource

# Bumps (direction, height, width): three of different sizes, not on a common plane of symmetry.
BUMPS = [((1, 0, 0), 0.45, 0.25), ((0, 1, 0.3), 0.3, 0.2), ((-0.5, -0.4, 1), 0.2, 0.15)]


def bumpy_sphere():
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(32)
    sphere.Update()
    mesh = sphere.GetOutput()
    points = mesh.GetPoints()
    units = [tuple(c / math.sqrt(sum(x * x for x in d)) for c in d) for d, _, _ in BUMPS]
    for i in range(points.GetNumberOfPoints()):
        p = points.GetPoint(i)
        n = math.sqrt(sum(x * x for x in p))
        u = [x / n for x in p]
        radius = 1.0
        for d, (_, height, width) in zip(units, BUMPS):
            angle = math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(u, d)))))
            radius += height * math.exp(-(angle / width) ** 2)
        points.SetPoint(i, [radius * x for x in u])
    mesh.GetPointData().SetNormals(None)
    return mesh


def main():
    source = bumpy_sphere()
    truth = vtkTransform()
    truth.Translate(0.5, -1.0, 2.0)
    truth.RotateWXYZ(70.0, 1.0, 2.0, 3.0)
    move = vtkTransformPolyDataFilter()
    move.SetInputData(source)
    move.SetTransform(truth)
    move.Update()
    target = move.GetOutput()

    aligner = cutaway.vtkCwOptimalAligner()
    aligner.SetInputData(source)
    aligner.SetTargetData(target)
    aligner.SetGridSize(32)
    aligner.SetBandwidth(8)
    aligner.AllowMirrorOff()
    moved = cutaway.update(aligner)
    found = vtkMatrix4x4()
    aligner.GetMatrix(found)
    assert tuple(aligner.GetMatrix()) == tuple(found.GetElement(r, c) for r in range(4)
                                               for c in range(4)), "the two matrices differ"
    assert not aligner.GetMirror()

    want = truth.GetMatrix()
    # Rotation error: the angle of R_true^T R_found (scale divided out).
    scale = abs(found.Determinant()) ** (1.0 / 3.0)
    trace = sum(want.GetElement(k, i) * found.GetElement(k, i) / scale
                for i in range(3) for k in range(3))
    error = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
    shift = math.sqrt(sum((found.GetElement(i, 3) - want.GetElement(i, 3)) ** 2 for i in range(3)))
    worst = max(math.dist(moved.GetPoint(i), target.GetPoint(i))
                for i in range(moved.GetNumberOfPoints()))
    print(f"rotation error {error:.2f} degrees, scale {scale:.4f}, translation error "
          f"{shift:.4f}, worst point {worst:.4f}, distance {aligner.GetDistance():.5f}")
    assert error < 3.0, f"rotation off by {error:.2f} degrees"
    assert abs(scale - 1.0) < 0.02, f"scale {scale}"
    assert shift < 0.02, f"translation off by {shift}"
    assert worst < 0.05, f"a moved point is {worst} from its target"
    return 0


if __name__ == "__main__":
    sys.exit(main())
