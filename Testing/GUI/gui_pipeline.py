"""Runs inside the real ParaView application (paraview --script=... --exit): the plugin is
on PV_PLUGIN_PATH, its filters must be in the "Harmonic Transfer" menu category, the
pipeline is built through the GUI's own Python, and a screenshot is saved. Writes
HT_GUI_RESULT ("ok" or the failures), because paraview's exit status does not tell."""
import os
import traceback

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, OutputPort, Render,
                             ResetCamera, SaveScreenshot, Show, Slice, Sphere, Transform)

result_path = os.environ["HT_GUI_RESULT"]
failures = []
try:
    import paraview.simple as simple

    expected = ["HTTetrahedralize", "HTBoundaryPartition", "HTHarmonicForms", "HTCuboidMap",
                "HTStructureTransfer", "HTMorph", "HTCheckerboard"]
    pxm = servermanager.ProxyManager()
    for name in expected:
        if not hasattr(simple, name):
            failures.append(f"{name} is not available: the plugin did not auto-load")
            continue
        prototype = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
        hints = prototype.GetHints() if prototype else None
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        category = menu.GetAttribute("category") if menu else None
        if category != "Harmonic Transfer":
            failures.append(f"{name} is in menu category {category!r}")
        documentation = prototype.GetDocumentation() if prototype else None
        if not documentation or not documentation.GetShortHelp():
            failures.append(f"{name} has no help text")
    if not failures:
        source = Sphere(ThetaResolution=32, PhiResolution=16)
        stretched = Transform(Input=source)
        stretched.Transform.Scale = [1.5, 1.0, 0.8]
        tets = simple.HTTetrahedralize(Input=stretched, TargetVertices=4000)
        patches = simple.HTBoundaryPartition(Input=tets)
        forms = simple.HTHarmonicForms(Input=OutputPort(patches, 0))
        cuboid = simple.HTCuboidMap(Input=forms)
        view = GetActiveViewOrCreate("RenderView")
        cut = Slice(Input=OutputPort(cuboid, 0))
        cut.SliceType.Normal = [0, 0, 1]
        display = Show(cut, view)
        ColorBy(display, ("POINTS", "u"))
        GetColorTransferFunction("u").RescaleTransferFunction(0.0, 1.0)
        Show(OutputPort(patches, 1), view).Opacity = 0.3
        ResetCamera(view)
        Render(view)
        png = os.environ.get("HT_GUI_SCREENSHOT", "gui.png")
        SaveScreenshot(png, view, ImageResolution=[800, 600])
        lo, hi = cuboid.PointData["u"].GetRange()
        if not (-1e-2 < lo < 1e-9 and 1 - 1e-9 < hi < 1 + 1e-2):
            failures.append(f"u range [{lo}, {hi}]")
        if not os.path.getsize(png) > 10000:
            failures.append("the screenshot is (nearly) empty")
except Exception:  # report anything the GUI's Python raised, then let the wrapper fail
    failures.append(traceback.format_exc())
with open(result_path, "w") as result:
    result.write("ok\n" if not failures else "\n".join(failures) + "\n")
