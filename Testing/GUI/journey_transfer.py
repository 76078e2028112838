"""Journey 3 in the real ParaView application (run_gui_test.sh): parameterize a sphere and
the blob, carry a multiblock of two structures (the knot and a small sphere, grouped with
Group Datasets) from the sphere into the blob with HT Structure Transfer, then carry a field
of the sphere (its elevation along x) onto the blob with HT Field Transfer and mesh the blob
with HT Hex Mesh from the transferred field's output. Checks each output and the screenshot
(the transferred field's two colour ends, the hex mesh's quality colours)."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])  # --script gives no __file__
import gui_journey  # noqa: E402
from gui_journey import DATA, OUT, bluish, check_screenshot, reddish  # noqa: E402


def parameterize(simple, path, vertices):
    tets = simple.HTTetrahedralize(Input=simple.OpenDataFile(path), TargetVertices=vertices)
    forms = simple.HTHarmonicForms(Input=simple.OutputPort(simple.HTBoundaryPartition(Input=tets), 0))
    # The harmonic map (no optimization): this journey is about the transfers, and the
    # optimization costs seconds per shape.
    return simple.HTCuboidMap(Input=forms, EnforceBijectivity=0)


def journey(j):
    from paraview import simple
    gui_journey.check_menu_category(j, simple, ["HTStructureTransfer", "HTFieldTransfer", "HTHexMesh"])
    if j.failures:
        return
    source = parameterize(simple, os.path.join(DATA, "sphere.vtp"), 1500)
    target = parameterize(simple, os.path.join(DATA, "blob.vtp"), 1500)
    knot = simple.OpenDataFile(os.path.join(DATA, "knot.vtp"))
    ball = simple.Sphere(Center=[0.0, 0.0, 0.0], Radius=0.2)
    structures = simple.GroupDatasets(Input=[knot, ball])
    transfer = simple.HTStructureTransfer(Source=simple.OutputPort(source, 0), Target=simple.OutputPort(target, 0),
                                          Structure=structures, ArapIterations=2)
    transfer.UpdatePipeline()
    info = transfer.GetDataInformation()
    blocks = info.DataInformation.GetNumberOfDataSets()
    j.check(info.GetDataSetTypeAsString() == "vtkMultiBlockDataSet" and blocks == 2,
            f"the transfer gave a {info.GetDataSetTypeAsString()} of {blocks} data sets, expected 2 blocks")
    expected_points = knot.GetDataInformation().GetNumberOfPoints() + ball.GetDataInformation().GetNumberOfPoints()
    j.check(info.GetNumberOfPoints() == expected_points,
            f"the transfer has {info.GetNumberOfPoints()} points, the structures {expected_points}")
    status = transfer.PointData["TransferStatus"].GetRange()
    j.note(f"transfer: {blocks} blocks, {info.GetNumberOfPoints()} points, TransferStatus in {status}")

    elevation = simple.Elevation(Input=simple.OutputPort(source, 0), LowPoint=[-1, 0, 0], HighPoint=[1, 0, 0])
    field = simple.HTFieldTransfer(Source=elevation, Target=simple.OutputPort(target, 0))
    field.UpdatePipeline()
    j.check("Elevation" in field.PointData.keys(), "HT Field Transfer did not carry the array Elevation")
    if "Elevation" in field.PointData.keys():
        lo, hi = field.PointData["Elevation"].GetRange()
        j.note(f"transferred Elevation in [{lo:.3f}, {hi:.3f}]")
        j.check(lo < 0.05 and hi > 0.95, f"transferred Elevation in [{lo}, {hi}], expected about [0, 1]")
    hexes = simple.HTHexMesh(Input=field, Dimensions=[7, 7, 7])
    hexes.UpdatePipeline()
    cells = hexes.GetDataInformation().GetNumberOfCells()
    # 6 x 6 x 6 hexes inside and the padding layer, one hex on each of the 6 x 6 quads of
    # the six faces (docs/decisions.md, section 30).
    j.check(cells == 216 + 6 * 36, f"HT Hex Mesh made {cells} cells, 6 x 6 x 6 and a padding layer of 216 expected")
    inverted = hexes.FieldData["InvertedHexahedra"].GetRange()[0] if "InvertedHexahedra" in hexes.FieldData.keys() else -1
    j.check(inverted == 0, f"HT Hex Mesh has {inverted} inverted hexahedra")
    j.check("ScaledJacobian" in hexes.CellData.keys(), "HT Hex Mesh has no ScaledJacobian")

    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    for proxy in list(simple.GetSources().values()):
        simple.Hide(proxy, view)
    moved = simple.Show(transfer, view)
    simple.ColorBy(moved, ("FIELD", "vtkBlockColors"))
    gui_journey.arrange_transfer_view(simple, view, simple.OutputPort(target, 0), field, hexes)
    view.CameraPosition = [3.4, -4.0, 9.0]
    view.CameraFocalPoint = [3.4, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.ResetCamera(view)
    view.CameraParallelProjection = 1
    simple.GetActiveCamera().Zoom(2.4)  # the reset fits a sphere: the wide picture is then mostly empty
    simple.Render(view)
    png = os.path.join(OUT, "transfer.png")
    simple.SaveScreenshot(png, view, ImageResolution=[1200, 450])
    check_screenshot(j, png, {"blue (low elevation)": (bluish, 0.02), "red (high elevation)": (reddish, 0.02)})


gui_journey.Journey().run(journey, window_png=os.path.join(OUT, "transfer_window.png"))
