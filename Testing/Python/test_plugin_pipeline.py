"""pvpython: load the plugin, run the four filters on a source, check the arrays, render."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (pvpython's own idiom)

LoadPlugin(os.environ["HT_PLUGIN"], ns=globals())
out_dir = os.environ.get("HT_TEST_OUTPUT", ".")
os.makedirs(out_dir, exist_ok=True)
failures = []

source = Ellipsoid = Sphere(ThetaResolution=40, PhiResolution=20)
scaled = Transform(Input=source)
scaled.Transform.Scale = [1.6, 1.0, 0.8]
tets = HTTetrahedralize(Input=scaled)
tets.TargetVertices = 6000
partition = HTBoundaryPartition(Input=tets)
forms = HTHarmonicForms(Input=OutputPort(partition, 0))
cuboid = HTCuboidMap(Input=forms)
cuboid.UpdatePipeline()

info = cuboid.GetDataInformation(0)
print("vertices:", info.GetNumberOfPoints(), "tets:", info.GetNumberOfCells())
if info.GetNumberOfPoints() < 3000:
    failures.append(f"only {info.GetNumberOfPoints()} vertices for a target of 6000")
for name in ("u", "v", "w"):
    array = cuboid.PointData[name]
    lo, hi = array.GetRange()
    print(f"{name} in [{lo:.6g}, {hi:.6g}]")
    if not (-1e-2 < lo < 1e-9 and 1 - 1e-9 < hi < 1 + 1e-2):
        failures.append(f"{name} range [{lo}, {hi}]")
for name in ("JacobianDeterminant", "Orientation"):
    if name not in cuboid.CellData.keys():
        failures.append(f"missing cell array {name}")
parameter_info = cuboid.GetDataInformation(1)
bounds = parameter_info.GetBounds()
print("cuboid bounds:", bounds)
if not (bounds[1] > bounds[3] > bounds[5] > 0):
    failures.append(f"cuboid extents do not follow the ellipsoid's axes: {bounds}")

# The memory guard: a size that cannot fit is refused before TetGen runs (the output
# stays empty), and the property to go ahead anyway is there, off by default.
huge = HTTetrahedralize(Input=scaled, TargetVertices=100000000)
if huge.IgnoreMemoryEstimate != 0:
    failures.append("IgnoreMemoryEstimate is on by default")
huge.UpdatePipeline()
if huge.GetDataInformation(0).GetNumberOfCells() != 0:
    failures.append("a target of 100000000 vertices was meshed")
Delete(huge)

# Render: the solid sliced and coloured by u, the patches beside it, the cuboid volume-rendered.
view = CreateView("RenderView")
view.ViewSize = [900, 450]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
slice_u = Slice(Input=OutputPort(cuboid, 0))
slice_u.SliceType.Normal = [0, 0, 1]
display = Show(slice_u, view)
ColorBy(display, ("POINTS", "u"))
lut = GetColorTransferFunction("u")
lut.ApplyPreset("Viridis (matplotlib)", True)
lut.RescaleTransferFunction(0.0, 1.0)
patches = Show(OutputPort(partition, 1), view)
ColorBy(patches, ("CELLS", "PatchId"))
patches.Opacity = 0.3
moved = Transform(Input=OutputPort(cuboid, 1))
moved.Transform.Translate = [3.0, 0.0, 0.0]
volume = Show(moved, view)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "w"))
view.CameraPosition = [1.5, -6, 4]
view.CameraFocalPoint = [1.5, 0, 0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
png = os.path.join(out_dir, "plugin_pipeline.png")
SaveScreenshot(png, view, ImageResolution=[900, 450])

from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
scalars = reader.GetOutput().GetPointData().GetScalars()
lo, hi = scalars.GetRange(0)
print("rendered", png, "red channel range", lo, hi)
if hi - lo < 50:
    failures.append("the rendered image is blank")

if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print("plugin pipeline ok")
