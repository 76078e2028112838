"""Run in the GUI's Python shell by xml_morph.xml after the VCR toolbar's First Frame and
Play: the ticks recorded by xml_morph_before_play.py visited every time step of the morph,
the time keeper is at the last step, the knot's bounds moved from the first tick to the
last; the view's screenshot shows the checkerboard's two colours; the window is grabbed
(xml_morph_window.png)."""
import os
import sys

import numpy

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import OUT, check_screenshot  # noqa: E402


def checks(j):
    from paraview import simple
    played, steps = gui_journey.xml_morph["played"], gui_journey.xml_morph["steps"]
    times = [round(t, 6) for t, _ in played]
    j.note(f"Play: {len(played)} ticks at times {times}")
    j.check(all(any(abs(s - t) < 1e-6 for t in times) for s in steps),
            f"Play did not visit every time step: {times} of {steps}")
    j.check(times == sorted(times), f"the ticks' times {times} are not increasing")
    j.check(abs(simple.GetTimeKeeper().Time - steps[-1]) < 1e-9,
            f"after Play the time is {simple.GetTimeKeeper().Time}, not the last step {steps[-1]}")
    if played:
        moved = float(numpy.abs(numpy.array(played[-1][1]) - numpy.array(played[0][1])).max())
        j.note(f"the knot's bounds moved by up to {moved:.3f} from the first tick to the last")
        j.check(moved > 0.05, f"the knot's bounds moved by only {moved:.4f} during the play")
    png = os.path.join(OUT, "xml_morph_view.png")
    simple.SaveScreenshot(png, simple.GetActiveView(), ImageResolution=[800, 300])
    # The demo colours the slice by the checkerboard preset (dark blue, light beige).
    dark, light = (0.125, 0.220, 0.376), (0.961, 0.871, 0.702)
    check_screenshot(j, png, {"checkerboard dark": (gui_journey.near(dark), 0.02),
                              "checkerboard light": (gui_journey.near(light), 0.02)})


journey = gui_journey.xml_morph["journey"]
journey.check_now(checks, window_png=os.path.join(OUT, "xml_morph_window.png"))
