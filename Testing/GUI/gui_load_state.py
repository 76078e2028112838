"""Runs inside the real ParaView application (paraview --script=... --exit, see
run_gui_test.sh): loads the plugin and examples/demo_pipeline.pvsm with its data searched
under Data/, as a user's script does, then checks the pipeline, the render view and a
screenshot. Writes HT_GUI_RESULT ("ok" and the timing, or the failures)."""
import os
import time
import traceback

result_path = os.environ["HT_GUI_RESULT"]
failures = []
summary = ""
try:
    from paraview import simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    root = os.environ["HT_SOURCE_DIR"]
    simple.LoadPlugin(os.environ["HT_PLUGIN"], ns=vars(simple))
    start = time.time()
    simple.LoadState(os.path.join(root, "examples", "demo_pipeline.pvsm"),
                     data_directory=os.path.join(root, "Data"))
    seconds = time.time() - start
    sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
    for name in ("blob cuboid map", "sphere cuboid map", "knot transfer", "morph", "blob checkerboard"):
        proxy = sources.get(name)
        if proxy is None:
            failures.append(f"no {name} in the loaded state")
        elif proxy.GetDataInformation(0).GetNumberOfPoints() == 0:
            failures.append(f"{name} is empty")
    views = simple.GetRenderViews()
    if not views:
        failures.append("the state made no render view")
    else:
        if simple.GetLayout(views[0]) is None:
            failures.append("the state's render view is in no layout, so the window does not show it")
        png = os.environ["HT_GUI_SCREENSHOT"]
        simple.SaveScreenshot(png, views[0], ImageResolution=[1200, 450])
        reader = vtkPNGReader()
        reader.SetFileName(png)
        reader.Update()
        image = reader.GetOutput()
        nx, ny, _ = image.GetDimensions()
        rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int).reshape(ny, nx, 3)
        background = (rgb == 255).all(axis=2)
        colours = len({tuple(p) for p in rgb[~background]})
        drawn = float((~background).mean())
        if colours < 50 or drawn < 0.05:
            failures.append(f"the screenshot is nearly blank: {drawn:.1%} drawn, {colours} colours")
        summary = f"state loaded in {seconds:.1f} s, {len(sources)} sources; screenshot {drawn:.1%} drawn, {colours} colours"
except Exception:  # report anything the GUI's Python raised, then let the wrapper fail
    failures.append(traceback.format_exc())
with open(result_path, "w") as result:
    result.write("ok\n" + summary + "\n" if not failures else "\n".join(failures) + "\n")
