"""pvpython: the user controls of HT Boundary Partition as a ParaView user sets them.

- Frame Rotation takes the angles of ParaView's Transform: an ellipsoid turned by a Transform
  with Rotate (a, b, c) and partitioned with Frame Rotation (a, b, c) gets the patch areas
  the unturned ellipsoid gets with World Axes; with World Axes the turned one does not.
- Locked labels made with Generate Ids and a Python Calculator (the workflow docs/filters.md
  describes) reach the filter through the LabelledSurface input.
No rendering.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403  (pvpython's own idiom)

LoadPlugin(os.environ["HT_PLUGIN"], ns=globals())
failures = []
angles = [30.0, 40.0, 50.0]
names = ["front", "back", "left", "right", "top", "bottom"]

sphere = Sphere(ThetaResolution=32, PhiResolution=16)
ellipsoid = Transform(Input=sphere)
ellipsoid.Transform.Scale = [1.6, 1.0, 0.7]
turned = Transform(Input=ellipsoid)
turned.Transform.Rotate = angles


def areas(source, frame, rotation=(0.0, 0.0, 0.0)):
    tets = HTTetrahedralize(Input=source)
    partition = HTBoundaryPartition(Input=tets)
    partition.Frame = frame
    partition.FrameRotation = list(rotation)
    partition.UpdatePipeline()
    fd = servermanager.Fetch(partition, idx=1).GetFieldData()
    if fd.GetArray("PatchArea_front") is None:
        failures.append(f"no PatchArea fields for frame {frame}")
        return [0.0] * 6
    return [fd.GetArray("PatchArea_" + n).GetValue(0) for n in names]


reference = areas(ellipsoid, "World Axes")
explicit = areas(turned, "Rotation", angles)
world = areas(turned, "World Axes")
print("reference (unturned, world axes):", [round(a, 5) for a in reference])
print("turned, Frame Rotation", angles, ":", [round(a, 5) for a in explicit])
print("turned, world axes:", [round(a, 5) for a in world])
total = sum(reference)
if max(abs(a - b) for a, b in zip(reference, explicit)) > 1e-3 * total:
    failures.append(f"Frame Rotation {angles} does not give the unturned areas: {explicit} vs {reference}")
if max(abs(a - b) for a, b in zip(reference, world)) < 2e-2 * total:
    failures.append(f"the world axes on the turned shape give the same areas: {world}")

# Locks: Generate Ids, then a Python Calculator on cell data naming the picked cells.
ids = GenerateIds(Input=ellipsoid)
locks = PythonCalculator(Input=ids, ArrayAssociation="Cell Data", ArrayName="LockedPatchId",
                         Expression="where(numpy.isin(CellIds, list(range(32))), 4, -1)")
tets = HTTetrahedralize(Input=locks)
partition = HTBoundaryPartition(Input=tets, LabelledSurface=locks)
partition.Frame = "World Axes"
partition.UpdatePipeline()
fd = servermanager.Fetch(partition, idx=1).GetFieldData()
locked = fd.GetArray("LockedTriangles")
print("locked triangles:", locked.GetValue(0) if locked else None)
if locked is None or locked.GetValue(0) != 32:
    failures.append(f"expected 32 locked triangles, got {locked.GetValue(0) if locked else None}")
if fd.GetArray("LayoutValid") is None or fd.GetArray("LayoutValid").GetValue(0) != 1:
    failures.append("the locked partition is not valid")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("partition controls ok")
