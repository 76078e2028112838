"""Journey 1 in the real ParaView application (run_gui_test.sh): open a surface
(Data/blob.vtp), apply the four parameterization filters of the Harmonic Transfer menu,
colour the solid by u, switch it to Volume. Checks the menu category, the u range and the
two screenshots (surface and volume: both ends of the colour map present), and grabs the
application window for the user guide."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])  # --script gives no __file__
import gui_journey  # noqa: E402
from gui_journey import DATA, OUT, bluish, check_screenshot, reddish  # noqa: E402

FILTERS = ["HTTetrahedralize", "HTBoundaryPartition", "HTHarmonicForms", "HTCuboidMap"]


def journey(j):
    from paraview import simple
    gui_journey.check_menu_category(j, simple, FILTERS)
    if j.failures:
        return
    surface = simple.OpenDataFile(os.path.join(DATA, "blob.vtp"))
    simple.RenameSource("blob.vtp", surface)
    # Each filter applied to the active source, as the menu does.
    simple.SetActiveSource(surface)
    tets = simple.HTTetrahedralize(TargetVertices=2000)
    patches = simple.HTBoundaryPartition()
    forms = simple.HTHarmonicForms(Input=simple.OutputPort(patches, 0))
    cuboid = simple.HTCuboidMap(Input=forms)
    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    solid = simple.Show(simple.OutputPort(cuboid, 0), view)
    simple.ColorBy(solid, ("POINTS", "u"))
    simple.GetColorTransferFunction("u").RescaleTransferFunction(0.0, 1.0)
    simple.Hide(tets, view)
    view.CameraPosition = [2.0, -6.0, 4.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.ResetCamera(view)
    simple.Render(view)
    lo, hi = cuboid.PointData["u"].GetRange()
    j.check(-1e-2 < lo < 1e-9 and 1 - 1e-9 < hi < 1 + 1e-2, f"u range [{lo}, {hi}]")
    j.note(f"u in [{lo:.4f}, {hi:.4f}], {cuboid.GetDataInformation().GetNumberOfCells()} tets")
    colours = {"blue (low u)": (bluish, 0.05), "red (high u)": (reddish, 0.05)}
    png = os.path.join(OUT, "parameterize_surface.png")
    simple.SaveScreenshot(png, view, ImageResolution=[800, 600])
    check_screenshot(j, png, colours)

    solid.SetRepresentationType("Volume")
    j.check(solid.Representation == "Volume", f"the representation is {solid.Representation}")
    simple.Render(view)
    png = os.path.join(OUT, "parameterize_volume.png")
    simple.SaveScreenshot(png, view, ImageResolution=[800, 600])
    # The default opacity ramp makes low u nearly transparent: red must dominate, blue may be faint.
    check_screenshot(j, png, {"red (high u)": (reddish, 0.05), "blue (low u)": (bluish, 0.005)})


gui_journey.Journey().run(journey, window_png=os.path.join(OUT, "parameterize_window.png"))
