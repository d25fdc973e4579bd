#!/usr/bin/python3
"""Contact sheet of an OBJ's connected components, for labelling furniture.json.

Usage (Debian's python3-vtk9; offscreen under Xvfb):
  xvfb-run -a -s "-screen 0 1920x1200x24" /usr/bin/python3 render_components.py MODEL.obj OUT.png [UP]

UP is the model's up axis (+x, -x, +y, -y, +z or -z; default +z). Tiles: views along +x, +y,
+z, all components coloured, then component k (red) in the model (grey), titled
"k (triangles, bounding-box diagonal / the model's)". Components are numbered as
cw::ConnectedComponents numbers them (filters/shape_search/cwPartInWhole.h): points of identical
coordinates merged, triangles fanned from each face's first corner in file order, component 0
the one holding triangle 0, component k + 1 the one holding the first triangle in no earlier
component. The labels were made from these pictures; a change of either numbering breaks them
(test_part_in_whole_shared pins some triangle counts).
"""
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray


def read_obj(path):
    pts, tris = [], []
    for line in open(path, errors="replace"):
        if line.startswith("v "):
            pts.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            idx = [int(t.split("/")[0]) for t in line.split()[1:]]
            idx = [i - 1 if i > 0 else len(pts) + i for i in idx]
            for k in range(1, len(idx) - 1):
                tris.append((idx[0], idx[k], idx[k + 1]))
    return np.array(pts), np.array(tris, dtype=np.int64).reshape(-1, 3)


def components(pts, tris):
    _, canon = np.unique(pts, axis=0, return_inverse=True)
    t = canon.ravel()[tris]
    parent = list(range(len(pts)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b, c in t:
        ra = find(a)
        parent[find(b)] = ra
        parent[find(c)] = ra
    order, labels = {}, []
    for a, _, _ in t:
        r = find(a)
        order.setdefault(r, len(order))
        labels.append(order[r])
    return np.array(labels), len(order)


def poly(pts, tris):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(pts.astype(float), deep=1))
    pd.SetPoints(p)
    cells = np.hstack([np.full((len(tris), 1), 3), tris]).astype(np.int64).ravel()
    ca = vtk.vtkCellArray()
    ca.SetCells(len(tris), numpy_to_vtkIdTypeArray(cells, deep=1))
    pd.SetPolys(ca)
    return pd


def actor(pd, color=None, opacity=1.0, scalars=None, n=1):
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(pd)
    if scalars is not None:
        pd.GetCellData().SetScalars(numpy_to_vtk(scalars.astype(float), deep=1))
        m.SetScalarRange(0, max(n - 1, 1))
    a = vtk.vtkActor()
    a.SetMapper(m)
    if color:
        a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    return a


def sheet(path, out, up_axis="+z", tile=220):
    pts, tris = read_obj(path)
    lab, n = components(pts, tris)
    cols = min(8, n + 4)
    rows = math.ceil((n + 4) / cols)
    rw = vtk.vtkRenderWindow()
    rw.SetOffScreenRendering(1)
    rw.SetSize(cols * tile, rows * tile)
    lo, hi = pts.min(0), pts.max(0)
    c, r, diag = (lo + hi) / 2, np.linalg.norm(hi - lo) / 2, np.linalg.norm(hi - lo)
    ax = "xyz".index(up_axis[1])
    up = np.zeros(3)
    up[ax] = 1 if up_axis[0] == "+" else -1
    side, side2 = np.zeros(3), np.zeros(3)
    side[(ax + 1) % 3], side2[(ax + 2) % 3] = 1, 1
    d = up * 0.6 + side + side2 * 1.3
    d /= np.linalg.norm(d)
    iso = vtk.vtkCamera()
    iso.SetFocalPoint(*c)
    iso.SetPosition(*(c + d * r * 3.2))
    iso.SetViewUp(*up)
    iso.SetViewAngle(35)
    for k in range(-4, n):
        i = k + 4
        x, y = i % cols, rows - 1 - i // cols
        ren = vtk.vtkRenderer()
        ren.SetViewport(x / cols, y / rows, (x + 1) / cols, (y + 1) / rows)
        ren.SetBackground(1, 1, 1)
        rw.AddRenderer(ren)
        if k < -1:  # a view along an axis
            cam = vtk.vtkCamera()
            axis = np.zeros(3)
            axis[k + 4] = 1
            cam.SetFocalPoint(*c)
            cam.SetPosition(*(c + axis * r * 3.2))
            cam.SetViewUp(*((0, 0, 1) if k + 4 == 1 else (0, 1, 0)))
            cam.SetViewAngle(35)
            ren.SetActiveCamera(cam)
        else:
            ren.SetActiveCamera(iso)
        if k < 0:
            ren.AddActor(actor(poly(pts, tris), scalars=lab, n=n))
            title = ["+x view", "+y view", "+z view", "all"][k + 4]
        else:
            ren.AddActor(actor(poly(pts, tris[lab != k]), (0.85, 0.85, 0.85), 0.35))
            ren.AddActor(actor(poly(pts, tris[lab == k]), (0.9, 0.1, 0.1)))
            size = np.linalg.norm(np.ptp(pts[np.unique(tris[lab == k])], 0)) / diag
            title = "%d (%d tris, %.2f)" % (k, (lab == k).sum(), size)
        t = vtk.vtkTextActor()
        t.SetInput(title)
        t.GetTextProperty().SetColor(0, 0, 0)
        t.GetTextProperty().SetFontSize(14)
        ren.AddActor2D(t)
    rw.Render()
    w = vtk.vtkWindowToImageFilter()
    w.SetInput(rw)
    w.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(out)
    png.SetInputConnection(w.GetOutputPort())
    png.Write()


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    sheet(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "+z")
