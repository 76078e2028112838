"""pvpython: the visual checks a person would want, rendered under Xvfb.

The blob is parameterized; the left half of the picture is a volume rendering of u on the
solid, the right half a slice through the solid coloured by HT Checkerboard's cell parity
CheckerboardCell (the cells cut at the box borders) with the plugin's two-colour preset. The PNG must not be blank: enough non-background pixels, many
distinct colours (the volume rendering), and both checkerboard colours in quantity with
sharp borders between them (the slice)."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (pvpython's own idiom)

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(root, "examples"))
import ht_presets  # noqa: E402

LoadPlugin(os.environ["HT_PLUGIN"], ns=globals())
out_dir = os.environ.get("HT_TEST_OUTPUT", ".")
os.makedirs(out_dir, exist_ok=True)
png = os.path.join(out_dir, "checkerboard_render.png")
if os.path.exists(png):
    os.remove(png)
failures = []

surface = XMLPolyDataReader(FileName=[os.path.join(root, "Data", "blob.vtp")])
tets = HTTetrahedralize(Input=surface, TargetVertices=5000)
partition = HTBoundaryPartition(Input=tets)
forms = HTHarmonicForms(Input=OutputPort(partition, 0))
cuboid = HTCuboidMap(Input=forms)
checker = HTCheckerboard(Input=OutputPort(cuboid, 0), Cells=6)
checker.UpdatePipeline()
info = checker.GetDataInformation()
for name, kind in (("Checkerboard", checker.PointData), ("CheckerboardCell", checker.CellData)):
    if name not in kind.keys():
        failures.append(f"missing array {name}")
lo, hi = checker.PointData["Checkerboard"].GetRange()
print(f"Checkerboard in [{lo:.3f}, {hi:.3f}]")
if not (lo < -0.5 and hi > 0.5):
    failures.append(f"Checkerboard range [{lo}, {hi}] does not alternate")

view = CreateView("RenderView")
view.ViewSize = [1000, 500]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
SetActiveView(view)

volume = Show(OutputPort(cuboid, 0), view)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "u"))
lut_u = GetColorTransferFunction("u")
lut_u.ApplyPreset("Viridis (matplotlib)", True)
lut_u.RescaleTransferFunction(0.0, 1.0)
GetOpacityTransferFunction("u").Points = [0.0, 0.3, 0.5, 0.0, 1.0, 0.8, 0.5, 0.0]

moved = Transform(Input=checker)
moved.Transform.Translate = [3.4, 0.0, 0.0]
cut = Slice(Input=moved)
cut.SliceType.Origin = [3.4, 0.0, 0.0]
cut.SliceType.Normal = [0.0, 0.3, 1.0]
slice_display = Show(cut, view)
ht_presets.color_by_checkerboard(slice_display, cells=True)
outline = Show(moved, view)
outline.SetRepresentationType("Feature Edges")
ColorBy(outline, None)
outline.AmbientColor = outline.DiffuseColor = [0.5, 0.5, 0.5]

view.CameraPosition = [1.7, -5.0, 6.0]
view.CameraFocalPoint = [1.7, 0.0, 0.0]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
view.CameraParallelScale = 1.0
GetActiveCamera().Zoom(1.8)
SaveScreenshot(png, view, ImageResolution=[1000, 500])

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
image = reader.GetOutput()
nx, ny, _ = image.GetDimensions()
rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int).reshape(ny, nx, 3)
background = (rgb == 255).all(axis=2)
left, right = rgb[:, : nx // 2], rgb[:, nx // 2:]
left_colours = len({tuple(p) for p in left[~background[:, : nx // 2]]})
filled_left = float((~background[:, : nx // 2]).mean())
print(f"left (volume of u): {filled_left:.1%} non-background, {left_colours} distinct colours")
if filled_left < 0.05 or left_colours < 50:
    failures.append("the volume rendering of u is blank or flat")


def near(pixels, colour, tolerance=40):
    return (abs(pixels - [int(255 * c) for c in colour]).sum(axis=-1) < tolerance)


dark, light = (0.125, 0.220, 0.376), (0.961, 0.871, 0.702)
dark_right, light_right = near(right, dark), near(right, light)
print(f"right (checkerboard slice): {dark_right.mean():.1%} dark, {light_right.mean():.1%} light pixels")
if dark_right.mean() < 0.02 or light_right.mean() < 0.02:
    failures.append("the checkerboard slice does not show both colours")
# Crisp borders: where dark and light pixels touch, almost no pixels between them are of
# an intermediate colour (a blurred, interpolated parity would give a band of them).
checker_pixels = dark_right | light_right
slice_pixels = ~background[:, nx // 2:]
edges = (dark_right[:, 1:] & light_right[:, :-1]).sum() + (light_right[:, 1:] & dark_right[:, :-1]).sum()
print(f"right: {edges} dark/light pixel pairs side by side; "
      f"{checker_pixels.sum() / max(slice_pixels.sum(), 1):.1%} of the drawn pixels are one of the two colours")
if edges < 20:
    failures.append("no sharp dark/light borders in the checkerboard slice")

if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print("checkerboard render ok:", png)
