"""pvpython: HT Align as a ParaView user chains it for a transfer.

An ellipsoid and a copy of it turned by a Transform (Rotate 30, 20, 40), scaled by 1.3 and
moved. The copy's tet mesh goes through HT Align (Source: the ellipsoid's Cuboid Map) and
HT Boundary Partition with Frame = Aligned:
- ICP and Landmarks (PolyPointSource points and the same points transformed) find the
  scale 1/1.3 and a fit of the copy onto the ellipsoid (AlignmentRms);
- HT Structure Transfer from the ellipsoid into the aligned copy reports FrameAngle ~0,
  into the copy partitioned on its own principal axes a FrameAngle above 5 degrees.
No rendering.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403  (pvpython's own idiom)

LoadPlugin(os.environ["HT_PLUGIN"], ns=globals())
failures = []

sphere = Sphere(ThetaResolution=32, PhiResolution=16)
ellipsoid = Transform(Input=sphere)
ellipsoid.Transform.Scale = [1.6, 1.0, 0.7]
copy = Transform(Input=ellipsoid)
copy.Transform.Rotate = [30.0, 20.0, 40.0]
copy.Transform.Scale = [1.3, 1.3, 1.3]
copy.Transform.Translate = [0.5, -1.0, 2.0]


def parameterized(tets, frame=0):
    partition = HTBoundaryPartition(Input=tets)
    partition.Frame = frame
    forms = HTHarmonicForms(Input=OutputPort(partition, 0))
    cuboid = HTCuboidMap(Input=forms)
    cuboid.EnforceBijectivity = 0
    return cuboid


def field(proxy, name, port=0):
    array = servermanager.Fetch(proxy, idx=port).GetFieldData().GetArray(name)
    return None if array is None else [array.GetComponent(0, k) for k in range(array.GetNumberOfComponents())]


source = parameterized(HTTetrahedralize(Input=ellipsoid, TargetVertices=1500))
copy_tets = HTTetrahedralize(Input=copy, TargetVertices=1500)
structure = Sphere(Radius=0.3, Center=[0.2, 0.1, 0.0])

landmarks = [[1.6, 0, 0], [0, 1.0, 0], [0, 0, 0.7], [-1.6, 0, 0], [0.5, 0.5, 0.2]]
source_points = PolyPointSource(Points=sum(landmarks, []))
target_points = Transform(Input=source_points)
target_points.Transform.Rotate = [30.0, 20.0, 40.0]
target_points.Transform.Scale = [1.3, 1.3, 1.3]
target_points.Transform.Translate = [0.5, -1.0, 2.0]

for method, name in ((2, "ICP"), (3, "Landmarks")):
    align = HTAlign(Target=copy_tets, Source=source)
    align.Method = method
    if method == 3:
        align.SourceLandmarks = source_points
        align.TargetLandmarks = target_points
    align.UpdatePipeline()
    scale = field(align, "AlignmentScale")
    rms = field(align, "AlignmentRms")
    frame = field(align, "AlignedFrame")
    print(name, "scale", scale, "rms", rms)
    if scale is None or abs(scale[0] - 1 / 1.3) > 1e-3:
        failures.append(f"{name}: AlignmentScale {scale}, expected {1 / 1.3}")
    if rms is None or rms[0] > 1e-2:
        failures.append(f"{name}: AlignmentRms {rms}")
    if frame is None or len(frame) != 9:
        failures.append(f"{name}: no AlignedFrame")
    aligned_copy = servermanager.Fetch(align, idx=1)
    if aligned_copy.GetNumberOfPoints() != servermanager.Fetch(copy_tets).GetNumberOfPoints():
        failures.append(f"{name}: the aligned copy has another point count")
    target = parameterized(OutputPort(align, 0), frame=4)
    transfer = HTStructureTransfer(Source=source, Target=target, Structure=structure)
    transfer.UpdatePipeline()
    angle = field(transfer, "FrameAngle")
    print(name, "frame angle", angle)
    if angle is None or angle[0] > 1e-6:
        failures.append(f"{name}: FrameAngle {angle} after alignment")

unaligned = parameterized(copy_tets)
transfer = HTStructureTransfer(Source=source, Target=unaligned, Structure=structure)
transfer.UpdatePipeline()
angle = field(transfer, "FrameAngle")
print("principal axes each: frame angle", angle)
if angle is None or angle[0] < 5:
    failures.append(f"unaligned: FrameAngle {angle}, expected above 5 degrees")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("align: ok")
