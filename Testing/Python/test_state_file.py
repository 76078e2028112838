"""pvpython: examples/demo_pipeline.pvsm loads (data found under Data/ by ParaView's
"search files under a directory" option), its pipeline runs, and its render is not blank."""
import os
import sys

from paraview import simple

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(root, "examples"))
import ht_presets  # noqa: E402

simple.LoadPlugin(os.environ["HT_PLUGIN"], ns=vars(simple))
ht_presets.import_presets()
out_dir = os.environ.get("HT_TEST_OUTPUT", ".")
os.makedirs(out_dir, exist_ok=True)
png = os.path.join(out_dir, "state_file.png")
if os.path.exists(png):
    os.remove(png)
failures = []

# From another working directory, so that nothing resolves by luck relative to the cwd.
os.chdir(out_dir)
state = os.path.join(root, "examples", "demo_pipeline.pvsm")
simple.LoadState(state, data_directory=os.path.join(root, "Data"), restrict_to_data_directory=True)
sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
print("sources:", sorted(sources))
for name in ("sphere.vtp", "blob.vtp", "knot.vtp"):
    reader = sources.get(name)
    if reader is None:
        failures.append(f"no reader {name}")
        continue
    value = reader.FileName
    path = value if isinstance(value, str) else value[0]
    print(name, "->", path)
    if not os.path.isfile(path) or os.path.realpath(os.path.dirname(path)) != os.path.realpath(os.path.join(root, "Data")):
        failures.append(f"{name} resolved to {path}")
for name in ("blob cuboid map", "sphere cuboid map", "knot transfer", "morph", "blob checkerboard"):
    proxy = sources.get(name)
    if proxy is None:
        failures.append(f"no {name} in the state")
        continue
    proxy.UpdatePipeline()
    points = proxy.GetDataInformation(0).GetNumberOfPoints()
    print(f"{name}: {points} points")
    if points == 0:
        failures.append(f"{name} is empty")

view = simple.GetActiveView() or simple.GetRenderViews()[0]
simple.SaveScreenshot(png, view, ImageResolution=[1200, 450])

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
image = reader.GetOutput()
nx, ny, _ = image.GetDimensions()
rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int).reshape(ny, nx, 3)
background = (rgb == 255).all(axis=2)
colours = len({tuple(p) for p in rgb[~background]})
# The three parts of the picture (morph, checkerboard slice, cuboid) each draw something.
thirds = [float((~background[:, k * nx // 3:(k + 1) * nx // 3]).mean()) for k in range(3)]
print(f"render: {float((~background).mean()):.1%} non-background, {colours} distinct colours, "
      f"thirds {[f'{t:.1%}' for t in thirds]}")
if colours < 50 or min(thirds) < 0.02:
    failures.append("the render of the state is blank or missing a part")

if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print("state file ok:", png)
