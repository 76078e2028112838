"""The checks of journey 1 clicked in the GUI (xml_parameterize.xml, run_xml_test.sh), run
in the GUI's Python shell after the clicks: the pipeline that the menu and the Apply button
made (the five sources in a chain, Target Vertices as typed), the Solid of HT Cuboid Map
shown as Volume coloured by u, u spanning [0, 1], the view's screenshot (both ends of the
colour map), and a grab of the window for a person to look at (xml_parameterize_window.png)."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import OUT, bluish, check_screenshot, reddish  # noqa: E402

EXPECTED = [("blob.vtp", "XMLPolyDataReader"), ("HTTetrahedralize1", "HTTetrahedralize"),
            ("HTBoundaryPartition1", "HTBoundaryPartition"), ("HTHarmonicForms1", "HTHarmonicForms"),
            ("HTCuboidMap1", "HTCuboidMap")]


def checks(j):
    from paraview import simple
    gui_journey.check_menu_category(j, simple, [xml for _, xml in EXPECTED[1:]])
    sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
    made = sorted((name, proxy.GetXMLName()) for name, proxy in sources.items())
    if not j.check(made == sorted(EXPECTED), f"the clicks made the sources {made}, expected {sorted(EXPECTED)}"):
        return
    for (name, _), (input_name, _) in zip(EXPECTED[1:], EXPECTED):
        connection = sources[name].SMProxy.GetProperty("Input")
        upstream, port = connection.GetProxy(0), connection.GetOutputPortForConnection(0)
        j.check(upstream is not None and port == 0
                and upstream.GetGlobalIDAsString() == sources[input_name].SMProxy.GetGlobalIDAsString(),
                f"{name}'s input is not {input_name}'s first output")
    j.check(sources["HTTetrahedralize1"].TargetVertices == 2000,
            f"Target Vertices is {sources['HTTetrahedralize1'].TargetVertices}, not the 2000 typed")
    cuboid = sources["HTCuboidMap1"]
    view = simple.GetActiveView()
    solid = simple.GetRepresentation(simple.OutputPort(cuboid, 0), view)
    j.check(solid.Visibility == 1, "the Solid of HT Cuboid Map is not shown")
    j.check(solid.Representation == "Volume", f"the Solid is shown as {solid.Representation}, not Volume")
    j.check(list(solid.ColorArrayName) == ["POINTS", "u"], f"the Solid is coloured by {list(solid.ColorArrayName)}")
    lo, hi = cuboid.PointData["u"].GetRange()
    j.check(-1e-2 < lo < 1e-9 and 1 - 1e-9 < hi < 1 + 1e-2, f"u range [{lo}, {hi}]")
    j.note(f"u in [{lo:.4f}, {hi:.4f}], {cuboid.GetDataInformation().GetNumberOfCells()} tets")
    png = os.path.join(OUT, "xml_parameterize_view.png")
    simple.SaveScreenshot(png, view, ImageResolution=[800, 600])
    # The default opacity ramp makes low u nearly transparent: red must dominate, blue may be faint.
    check_screenshot(j, png, {"red (high u)": (reddish, 0.05), "blue (low u)": (bluish, 0.005)}, background=None)


gui_journey.Journey().check_now(checks, window_png=os.path.join(OUT, "xml_parameterize_window.png"))
