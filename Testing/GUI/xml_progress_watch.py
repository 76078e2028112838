"""Run in the GUI's Python shell by xml_progress.xml before the Apply that runs HT Cuboid Map:
records every progress event that reaches the application's progress handler (the object
whose events pqProgressManager passes to the status bar's progress bar), and grabs the
window at the first event of HT Cuboid Map at 50% or more and the first at 70% or more. The
observer has a lower priority than pqProgressManager's, so it runs after the status bar got
the event (and repainted: pqProgressWidget::updateUI calls QWidget::repaint)."""
import os
import sys

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import OUT  # noqa: E402
from paraview import servermanager  # noqa: E402

_handler = servermanager.ActiveConnection.Session.GetProgressHandler()
gui_journey.xml_progress = {"events": [], "grabs": []}


def _on_progress(caller, event):
    text, value = caller.GetLastProgressText() or "", caller.GetLastProgress()
    gui_journey.xml_progress["events"].append((text, value))
    grabs = gui_journey.xml_progress["grabs"]
    if text.startswith("HT Cuboid Map") and len(grabs) < 2 and value >= (50, 70)[len(grabs)]:
        png = os.path.join(OUT, f"xml_progress_during{len(grabs)}.png")
        gui_journey.grab_window(png)
        grabs.append((png, value))


gui_journey.xml_progress["observer"] = _handler.AddObserver("ProgressEvent", _on_progress, -1.0)
