"""The checks of journey 3 clicked in the GUI (xml_transfer.xml, run_xml_test.sh), run in
the GUI's Python shell after the clicks: the inputs that the Pipeline Browser's selections
and the input dialogs gave (the group of the knot and the sphere, HT Structure Transfer's
Source, Target and Structure, the Elevation on the sphere's Solid, HT Field Transfer's
Source and Target, HT Hex Mesh on HT Field Transfer), the outputs as journey_transfer.py
checks them (a multiblock of 2 blocks with the structures' points, all transferred inside
the blob; Elevation carried over in about [0, 1]; 6 x 6 x 6 hexes and the padding layer, 0
inverted), then the view arranged as journey_transfer.py's (the structures in the blob's
outline, a slice coloured by Elevation, the hex mesh by Scaled Jacobian), its screenshot
(both ends of Elevation); grab_and_finish(), the XML's last event, grabs the window once
Qt has painted that view (xml_transfer_window.png). paraview's
--test-baseline then compares this view with Baseline/xml_transfer.png."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import OUT, bluish, check_screenshot, reddish  # noqa: E402

EXPECTED = {"sphere.vtp": "XMLPolyDataReader", "blob.vtp": "XMLPolyDataReader", "knot.vtp": "XMLPolyDataReader",
            "HTTetrahedralize1": "HTTetrahedralize", "HTTetrahedralize2": "HTTetrahedralize",
            "HTBoundaryPartition1": "HTBoundaryPartition", "HTBoundaryPartition2": "HTBoundaryPartition",
            "HTHarmonicForms1": "HTHarmonicForms", "HTHarmonicForms2": "HTHarmonicForms",
            "HTCuboidMap1": "HTCuboidMap", "HTCuboidMap2": "HTCuboidMap", "Sphere1": "SphereSource",
            "GroupDatasets1": "GroupDataSets", "HTStructureTransfer1": "HTStructureTransfer",
            "Elevation1": "ElevationFilter", "HTFieldTransfer1": "HTFieldTransfer", "HTHexMesh1": "HTHexMesh"}


def inputs(proxy, name):
    """The (source name, port) pairs connected to the input property name of proxy."""
    from paraview import simple
    prop = proxy.SMProxy.GetProperty(name)
    names = {p.SMProxy.GetGlobalIDAsString(): n for (n, _), p in simple.GetSources().items()}
    return [(names.get(prop.GetProxy(i).GetGlobalIDAsString()), prop.GetOutputPortForConnection(i))
            for i in range(prop.GetNumberOfProxies())]


def checks(j):
    from paraview import simple
    gui_journey.check_menu_category(j, simple, ["HTStructureTransfer", "HTFieldTransfer", "HTHexMesh"])
    sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
    made = {name: proxy.GetXMLName() for name, proxy in sources.items()}
    if not j.check(made == EXPECTED, f"the clicks made the sources {sorted(made.items())}, expected {sorted(EXPECTED.items())}"):
        return
    sphere_map = sources["HTCuboidMap1"] if inputs(sources["HTCuboidMap1"], "Input") == [("HTHarmonicForms1", 0)] else None
    j.check(inputs(sources["HTTetrahedralize1"], "Input") == [("sphere.vtp", 0)], "HTTetrahedralize1 is not on the sphere")
    j.check(inputs(sources["HTTetrahedralize2"], "Input") == [("blob.vtp", 0)], "HTTetrahedralize2 is not on the blob")
    j.check(sphere_map is not None, "HTCuboidMap1 is not the end of the first chain")
    j.check(sorted(inputs(sources["GroupDatasets1"], "Input")) == [("Sphere1", 0), ("knot.vtp", 0)],
            f"Group Datasets' inputs are {inputs(sources['GroupDatasets1'], 'Input')}, not the knot and the sphere")
    transfer = sources["HTStructureTransfer1"]
    for port, expected in (("Source", [("HTCuboidMap1", 0)]), ("Target", [("HTCuboidMap2", 0)]),
                           ("Structure", [("GroupDatasets1", 0)])):
        j.check(inputs(transfer, port) == expected,
                f"HT Structure Transfer's {port} is {inputs(transfer, port)}, not {expected} (the input dialog)")
    j.check(transfer.ArapIterations == 2, f"ARAP Iterations is {transfer.ArapIterations}, not the 2 typed")
    elevation, field, hexes = sources["Elevation1"], sources["HTFieldTransfer1"], sources["HTHexMesh1"]
    j.check(inputs(elevation, "Input") == [("HTCuboidMap1", 0)], f"the Elevation's input is {inputs(elevation, 'Input')}")
    j.check(list(elevation.LowPoint) == [-1, 0, 0] and list(elevation.HighPoint) == [1, 0, 0],
            f"the Elevation goes from {list(elevation.LowPoint)} to {list(elevation.HighPoint)}")
    for port, expected in (("Source", [("Elevation1", 0)]), ("Target", [("HTCuboidMap2", 0)])):
        j.check(inputs(field, port) == expected, f"HT Field Transfer's {port} is {inputs(field, port)}, not {expected}")
    j.check(inputs(hexes, "Input") == [("HTFieldTransfer1", 0)], f"HT Hex Mesh's input is {inputs(hexes, 'Input')}")
    if j.failures:
        return

    info = transfer.GetDataInformation()
    blocks = info.DataInformation.GetNumberOfDataSets()
    j.check(info.GetDataSetTypeAsString() == "vtkMultiBlockDataSet" and blocks == 2,
            f"the transfer gave a {info.GetDataSetTypeAsString()} of {blocks} data sets, expected 2 blocks")
    expected_points = sum(sources[n].GetDataInformation().GetNumberOfPoints() for n in ("knot.vtp", "Sphere1"))
    j.check(info.GetNumberOfPoints() == expected_points,
            f"the transfer has {info.GetNumberOfPoints()} points, the structures {expected_points}")
    status = transfer.PointData["TransferStatus"].GetRange()
    j.check(status == (0.0, 0.0), f"TransferStatus in {status}: not every point was carried inside the target")
    moved, blob = info.GetBounds(), sources["HTCuboidMap2"].GetDataInformation(0).GetBounds()
    j.check(all(blob[2 * a] - 1e-6 <= moved[2 * a] and moved[2 * a + 1] <= blob[2 * a + 1] + 1e-6 for a in range(3)),
            f"the transferred structures' bounds {moved} are not inside the blob's {blob}")
    j.note(f"transfer: {blocks} blocks, {info.GetNumberOfPoints()} points, TransferStatus in {status}")
    j.check("Elevation" in field.PointData.keys(), "HT Field Transfer did not carry the array Elevation")
    if "Elevation" in field.PointData.keys():
        lo, hi = field.PointData["Elevation"].GetRange()
        j.note(f"transferred Elevation in [{lo:.3f}, {hi:.3f}]")
        j.check(lo < 0.05 and hi > 0.95, f"transferred Elevation in [{lo}, {hi}], expected about [0, 1]")
    cells = hexes.GetDataInformation().GetNumberOfCells()
    j.check(cells == 216 + 6 * 36, f"HT Hex Mesh made {cells} cells, 6 x 6 x 6 and a padding layer of 216 expected")
    inverted = hexes.FieldData["InvertedHexahedra"].GetRange()[0] if "InvertedHexahedra" in hexes.FieldData.keys() else -1
    j.check(inverted == 0, f"HT Hex Mesh has {inverted} inverted hexahedra")
    j.note(f"hex mesh: {cells} cells, {inverted:.0f} inverted")

    # The view as journey_transfer.py's, for the picture and the baseline.
    view = simple.GetActiveView()
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    for proxy in list(simple.GetSources().values()):
        for port in range(proxy.GetNumberOfOutputPorts()):
            simple.Hide(simple.OutputPort(proxy, port), view)
    shown = simple.Show(transfer, view)
    simple.ColorBy(shown, ("FIELD", "vtkBlockColors"))
    simple.HideScalarBarIfNotNeeded(simple.GetColorTransferFunction("vtkBlockColors"), view)
    gui_journey.arrange_transfer_view(simple, view, simple.OutputPort(sources["HTCuboidMap2"], 0), field, hexes)
    for array in ("Elevation", "ScaledJacobian", "vtkBlockColors"):
        simple.GetScalarBar(simple.GetColorTransferFunction(array), view).Visibility = 0
    view.CameraPosition = [3.4, -4.0, 9.0]
    view.CameraFocalPoint = [3.4, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.ResetCamera(view)
    view.CameraParallelProjection = 1
    simple.GetActiveCamera().Zoom(2.4)
    simple.SetActiveSource(hexes)  # not the last Transform: its box widget would be drawn
    simple.Render(view)
    png = os.path.join(OUT, "xml_transfer_view.png")
    simple.SaveScreenshot(png, view, ImageResolution=[1200, 450])
    check_screenshot(j, png, {"blue (low elevation)": (bluish, 0.02), "red (high elevation)": (reddish, 0.02)})


def grab_and_finish():
    """The XML's next event: the window grabbed once Qt has painted the arranged view."""
    journey.failures.pop()
    journey.check(gui_journey.grab_window(os.path.join(OUT, "xml_transfer_window.png")),
                  "the application's window is not on the display")
    journey.write_result()


journey = gui_journey.Journey()
journey.check_now(checks)
journey.failures.append("the clicks stopped before grab_and_finish() (xml_transfer.xml's last event)")
journey.write_result()
