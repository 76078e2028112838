"""Shapes the map was never tuned on, written as OBJ files into OUTDIR:

- each mesh of ../shared/data turned by three random rotations (seeded: the same every
  run; -rotated, -rotated2, -rotated3);
- bunny, spot, max-planck and mannequin bent, tapered and twisted (smooth deformations
  of the normalized shape, amounts below);
- implicit shapes made here: a body with five limbs of different lengths (the
  protrusions the harmonic map squeezes), a dumbbell with a thin neck (also turned by a
  random rotation), a bent slab, a bone (a thin shaft along a diagonal with knobbed ends),
  a peanut, a chain of three balls on a thin rod, an elbow of two capsules, a hand (a palm
  of three capsules, four fingers and a thumb) and a branching vessel; each is
  the zero level set of a smooth union of capsules, extracted by flying edges and
  decimated with its topology kept.

Run with /usr/bin/python3 (it sees ParaView's VTK):
    /usr/bin/python3 bench/make_unseen_shapes.py OUTDIR [SEED]
Prints one line per shape: name, vertices, triangles.
"""
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import (vtkCleanPolyData, vtkDecimatePro, vtkFlyingEdges3D,
                                       vtkPolyDataNormals, vtkTriangleFilter)
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkOBJWriter

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "shared", "data")


def read(path):
    reader = vtkOBJReader()
    reader.SetFileName(path)
    reader.Update()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    return clean.GetOutput()


def write(poly, path):
    writer = vtkOBJWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    writer.Write()


def with_points(poly, xyz):
    out = poly.NewInstance()
    out.DeepCopy(poly)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    out.SetPoints(points)
    return out


def random_rotation(rng):
    # Uniform on SO(3): a normalized Gaussian quaternion.
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    a, b, c, d = q
    return np.array([
        [a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
        [2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)],
        [2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d]])


def normalized(xyz):
    """Centred, longest principal extent 2, in principal axes (x longest)."""
    centre = xyz.mean(axis=0)
    p = xyz - centre
    _, vectors = np.linalg.eigh(np.cov(p.T))
    p = p @ vectors[:, ::-1]
    return p / (np.abs(p).max() + 1e-300)


def bend(xyz, angle=math.radians(90)):
    # Bends the x axis into an arc of total angle `angle` in the x-y plane.
    p = normalized(xyz)
    radius = 2.0 / angle
    theta = p[:, 0] / radius
    r = radius - p[:, 1]
    return np.stack([r * np.sin(theta), radius - r * np.cos(theta), p[:, 2]], axis=1)


def taper(xyz, amount=0.6):
    # Scales y and z from 1 + amount/2 at x = -1 down to 1 - amount/2 at x = 1.
    p = normalized(xyz)
    s = 1.0 - amount * (p[:, 0] + 1.0) / 2.0 + amount / 2.0
    return np.stack([p[:, 0], p[:, 1] * s, p[:, 2] * s], axis=1)


def twist(xyz, angle=math.radians(120)):
    # Turns each slice x = const about the x axis by angle * (x + 1) / 2.
    p = normalized(xyz)
    t = angle * (p[:, 0] + 1.0) / 2.0
    c, s = np.cos(t), np.sin(t)
    return np.stack([p[:, 0], c * p[:, 1] - s * p[:, 2], s * p[:, 1] + c * p[:, 2]], axis=1)


def capsule_distance(points, a, b, radius):
    ab = b - a
    if ab @ ab < 1e-24:  # a ball
        return np.linalg.norm(points - a, axis=1) - radius
    t = np.clip(((points - a) @ ab) / (ab @ ab), 0.0, 1.0)
    closest = a + t[:, None] * ab
    return np.linalg.norm(points - closest, axis=1) - radius


def smooth_union(distances, k=0.08):
    # Polynomial smooth minimum, one capsule at a time.
    d = distances[0]
    for e in distances[1:]:
        h = np.clip(0.5 + 0.5 * (e - d) / k, 0.0, 1.0)
        d = e * (1 - h) + d * h - k * h * (1 - h)
    return d


def implicit_surface(capsules, bounds=1.6, n=120, target_triangles=12000):
    axis = np.linspace(-bounds, bounds, n)
    z, y, x = np.meshgrid(axis, axis, axis, indexing="ij")
    grid = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    d = smooth_union([capsule_distance(grid, np.array(a), np.array(b), r) for a, b, r in capsules])
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    spacing = axis[1] - axis[0]
    image.SetSpacing(spacing, spacing, spacing)
    image.SetOrigin(-bounds, -bounds, -bounds)
    image.GetPointData().SetScalars(numpy_to_vtk(d.astype(np.float64), deep=True))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(contour.GetOutputPort())
    triangles.Update()
    count = triangles.GetOutput().GetNumberOfCells()
    decimate = vtkDecimatePro()
    decimate.SetInputConnection(triangles.GetOutputPort())
    decimate.SetTargetReduction(max(0.0, 1.0 - target_triangles / max(count, 1)))
    decimate.PreserveTopologyOn()
    decimate.SplittingOff()
    decimate.BoundaryVertexDeletionOff()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(decimate.GetOutputPort())
    normals = vtkPolyDataNormals()  # outward, consistent orientation
    normals.SetInputConnection(clean.GetOutputPort())
    normals.ComputePointNormalsOff()
    normals.ConsistencyOn()
    normals.AutoOrientNormalsOn()
    normals.SplittingOff()
    normals.Update()
    out = normals.GetOutput()
    out.GetCellData().Initialize()
    out.GetPointData().Initialize()
    return out


def implicit_shapes():
    limbs = [((0, 0, 0), (0, 0, 0.05), 0.55)]  # body
    for (direction, length, radius) in [((1, 0.2, 0), 1.1, 0.14), ((-1, 0.3, 0.1), 0.9, 0.16),
                                        ((0.2, -1, 0.3), 1.0, 0.12), ((0.1, 0.6, -1), 0.8, 0.18),
                                        ((-0.3, -0.4, 1), 1.05, 0.10)]:
        u = np.array(direction, dtype=float)
        u /= np.linalg.norm(u)
        limbs.append((tuple(0.3 * u), tuple(length * u), radius))
    dumbbell = [((-0.9, 0, 0), (-0.9, 0, 0), 0.5), ((0.9, 0, 0), (0.9, 0, 0), 0.45),
                ((-0.9, 0, 0), (0.9, 0, 0), 0.12)]
    slab = [((-1.1 + 0.22 * i, 0.25 * math.sin(0.22 * i * 1.6), -0.5), (-1.1 + 0.22 * i, 0.25 * math.sin(0.22 * i * 1.6), 0.5), 0.12)
            for i in range(11)]
    d = np.array((1, 0.5, 0.3)) / np.linalg.norm((1, 0.5, 0.3))
    e = np.cross(d, (0, 0, 1))
    e /= np.linalg.norm(e)
    ball = lambda c, r: (tuple(c), tuple(c), r)  # noqa: E731
    bone = [(tuple(-0.95 * d), tuple(0.95 * d), 0.11), ball(-1.05 * d + 0.12 * e, 0.22),
            ball(-1.05 * d - 0.12 * e, 0.22), ball(1.05 * d, 0.26), ball(1.1 * d + 0.15 * e, 0.16)]
    peanut = [ball((-0.45, 0, 0), 0.55), ball((0.45, 0.05, 0), 0.5)]
    chain = [ball((-1.0, 0, 0), 0.33), ball((0, 0, 0), 0.33), ball((1.0, 0, 0), 0.33),
             ((-1.0, 0, 0), (1.0, 0, 0), 0.1)]
    elbow = [((-0.9, -0.6, 0), (0.5, -0.6, 0), 0.25), ((0.5, -0.6, 0), (0.5, 0.9, 0), 0.25)]
    hand = [((-0.35, y, 0), (0.25, y, 0), 0.16) for y in (-0.25, 0, 0.25)]  # palm
    hand += [((0.25, y, 0), (0.25 + length, 1.2 * y, 0), 0.07)
             for y, length in ((-0.3, 0.55), (-0.1, 0.75), (0.1, 0.8), (0.3, 0.65))]
    hand += [((-0.1, -0.35, 0), (0.25, -0.8, 0.05), 0.08)]  # thumb
    vessel = [((-1.2, 0, 0), (0, 0, 0), 0.16), ((0, 0, 0), (0.9, 0.6, 0.1), 0.12),
              ((0, 0, 0), (0.8, -0.5, -0.1), 0.13), ((0.8, -0.5, -0.1), (1.3, -0.4, 0.3), 0.09),
              ((0.8, -0.5, -0.1), (1.25, -1.0, -0.2), 0.09)]
    return {"limbs": limbs, "dumbbell": dumbbell, "slab": slab, "bone": bone, "peanut": peanut,
            "chain": chain, "elbow": elbow, "hand": hand, "vessel": vessel}


def main():
    out = sys.argv[1]
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 20261220
    rng = np.random.default_rng(seed)
    os.makedirs(out, exist_ok=True)
    shapes = {}
    meshes = ["bunny", "spot", "max-planck", "mannequin", "fandisk", "armadillo"]
    for mesh in meshes:
        path = os.path.join(DATA, mesh + ".obj")
        if not os.path.exists(path):
            print(f"skip {mesh}: {path} is absent", file=sys.stderr)
            continue
        poly = read(path)
        xyz = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
        shapes[f"{mesh}-rotated"] = with_points(poly, xyz @ random_rotation(rng).T)
        if mesh in ("bunny", "spot", "max-planck", "mannequin"):
            for name, deform in (("bent", bend), ("tapered", taper), ("twisted", twist)):
                shapes[f"{mesh}-{name}"] = with_points(poly, deform(xyz))
    for name, capsules in implicit_shapes().items():
        shapes[name] = implicit_surface(capsules)
    # Drawn after the meshes' rotations, so those stay what they were before this shape.
    xyz = vtk_to_numpy(shapes["dumbbell"].GetPoints().GetData()).astype(np.float64)
    shapes["dumbbell-turned"] = with_points(shapes["dumbbell"], xyz @ random_rotation(rng).T)
    # Two more random rotations of each mesh (drawn last, so the shapes above stay as they were).
    for mesh in meshes:
        path = os.path.join(DATA, mesh + ".obj")
        if os.path.exists(path):
            poly = read(path)
            xyz = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
            for k in (2, 3):
                shapes[f"{mesh}-rotated{k}"] = with_points(poly, xyz @ random_rotation(rng).T)
    for name, poly in shapes.items():
        write(poly, os.path.join(out, name + ".obj"))
        print(name, poly.GetNumberOfPoints(), poly.GetNumberOfCells())


if __name__ == "__main__":
    main()
