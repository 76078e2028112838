"""Journey 4 in the real ParaView application (run_gui_test.sh): while the parameterization
filters run, their progress reaches the application's progress handler, the object whose
ProgressEvent pqProgressManager turns into the status bar's progress bar and text. Checks
that events arrive from each filter, with the text "HT <filter>: <stage>" and increasing
values, checks the view's screenshot at the end, and grabs the window while HT Cuboid Map runs
(progress_window.png). Run from this script (paraview --script), the status bar's bar stays
empty in that grab, though the same events reach the handler; run from the Apply button, it
shows the progress (xml_progress.xml, gui.xml_progress, which checks the grabs).

Cancel: ParaView 5.11's abort button in the status bar does not reach filters in a built-in
session (docs/troubleshooting.md); the filters do honour AbortExecute (TestProgress)."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])  # --script gives no __file__
import gui_journey  # noqa: E402
from gui_journey import DATA, OUT, bluish, check_screenshot, reddish  # noqa: E402

LABELS = ["HT Tetrahedralize", "HT Boundary Partition", "HT Harmonic Forms", "HT Cuboid Map"]


def journey(j):
    from paraview import servermanager, simple

    handler = servermanager.ActiveConnection.Session.GetProgressHandler()
    events = []
    window = os.path.join(OUT, "progress_window.png")
    if os.path.exists(window):
        os.remove(window)

    def on_progress(caller, event):
        text = caller.GetLastProgressText() or ""
        events.append((text, caller.GetLastProgress()))
        # Once, half-way through the cuboid map, a few events after the status bar got the
        # first (observers run in turn): what the user sees there.
        cuboid_events = sum(1 for t, _ in events if t.startswith("HT Cuboid Map"))
        if cuboid_events == 5 and not os.path.exists(window):
            gui_journey.grab_window(window)

    observer = handler.AddObserver("ProgressEvent", on_progress)
    surface = simple.OpenDataFile(os.path.join(DATA, "blob.vtp"))
    tets = simple.HTTetrahedralize(Input=surface, TargetVertices=3000)
    patches = simple.HTBoundaryPartition(Input=tets)
    forms = simple.HTHarmonicForms(Input=simple.OutputPort(patches, 0))
    cuboid = simple.HTCuboidMap(Input=forms)
    view = simple.GetActiveViewOrCreate("RenderView")
    # Show, as Apply does: the representation's update runs the filters with progress on.
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    simple.ColorBy(simple.Show(simple.OutputPort(cuboid, 0), view), ("POINTS", "u"))
    simple.GetColorTransferFunction("u").RescaleTransferFunction(0.0, 1.0)
    simple.ResetCamera(view)
    simple.Render(view)
    handler.RemoveObserver(observer)
    png = os.path.join(OUT, "progress_result.png")
    simple.SaveScreenshot(png, view, ImageResolution=[800, 600])
    check_screenshot(j, png, {"blue (low u)": (bluish, 0.05), "red (high u)": (reddish, 0.05)})

    texts = sorted({text for text, _ in events})
    j.note(f"{len(events)} progress events, texts: {texts}")
    # The handler forwards at most one event per 0.1 s, so a filter that runs faster (HT
    # Boundary Partition here) may send none: each that does has the text of its filter and
    # stage; the two long filters must.
    ours = [(text, value) for text, value in events if text.startswith("HT ")]
    strange = sorted({text for text, _ in ours if not any(text.startswith(label + ": ") for label in LABELS)})
    j.check(not strange, f"progress texts not of the form 'HT <filter>: <stage>': {strange}")
    for label in LABELS:
        values = [value for text, value in ours if text.startswith(label + ": ")]
        j.check(all(0 <= v <= 100 for v in values), f"{label}: progress values {values} not in 0..100")
        j.check(values == sorted(values), f"{label}: progress values {values} decrease")
        j.note(f"{label}: {len(values)} events, {values}")
    for label in ("HT Harmonic Forms", "HT Cuboid Map"):
        j.check(any(text.startswith(label + ": ") for text, _ in ours),
                f"no progress event with the text '{label}: <stage>' reached the progress handler")
    j.check(any(text.startswith("HT Cuboid Map") and 0 < value < 100 for text, value in events),
            "no intermediate progress of HT Cuboid Map")
    # Not checked here: from this script the grab shows the status bar's progress bar empty
    # (cause not pinned down); from the Apply button it is filled (gui.xml_progress checks it).
    j.note(f"window during HT Cuboid Map: {window if os.path.exists(window) else 'not grabbed'}")


# The window must be on the display before the filters run, for the grab during the run.
gui_journey.Journey().run(journey, when_shown=True)
