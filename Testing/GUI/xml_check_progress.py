"""Run in the GUI's Python shell by xml_progress.xml after the Apply that ran HT Cuboid Map:
the progress events recorded by xml_progress_watch.py (from HT Cuboid Map, with the text
"HT Cuboid Map: <stage>", increasing), and the window grabbed during the run: the status
bar's progress bar (the bottom strip of the window, in Qt's highlight blue) is filled, its
fill grows from the first grab to the second in proportion to the progress values, and a
grab after the run shows no fill."""
import os
import sys

import numpy

sys.path.insert(0, os.environ["HT_GUI_DIR"])
import gui_journey  # noqa: E402
from gui_journey import OUT, read_png  # noqa: E402

HIGHLIGHT = numpy.array([48, 140, 198])  # the progress bar's fill (Qt's default highlight)


def status_bar_fill(png):
    """(left, right) columns of the progress bar's fill in the status bar of the window grab
    png (the 30 rows above the window's bottom edge; Xvfb without a window manager is black
    outside the window), or None when there is no fill."""
    rgb = read_png(png)
    rows = numpy.where(rgb.sum(axis=2).max(axis=1) > 0)[0]
    strip = rgb[rows.max() - 30:rows.max() + 1]
    fill = numpy.abs(strip - HIGHLIGHT).sum(axis=2) < 40
    columns = numpy.where(fill.sum(axis=0) >= 5)[0]
    return (int(columns.min()), int(columns.max())) if len(columns) >= 10 else None


def checks(j):
    from paraview import servermanager
    state = gui_journey.xml_progress
    servermanager.ActiveConnection.Session.GetProgressHandler().RemoveObserver(state["observer"])
    events = state["events"]
    cuboid = [value for text, value in events if text.startswith("HT Cuboid Map")]
    j.note(f"{len(events)} progress events, {len(cuboid)} of HT Cuboid Map from {min(cuboid, default=None)}% "
           f"to {max(cuboid, default=None)}%")
    j.check(len(cuboid) >= 5, "fewer than 5 progress events of HT Cuboid Map reached the progress handler")
    j.check(cuboid == sorted(cuboid), "HT Cuboid Map's progress values decrease")
    texts = sorted({text for text, _ in events if text.startswith("HT Cuboid Map")})
    j.check(all(text.startswith("HT Cuboid Map: ") for text in texts), f"progress texts {texts}")
    grabs = state["grabs"]
    if not j.check(len(grabs) == 2, f"{len(grabs)} grabs during the run, expected 2 (at 50% and 70%)"):
        return
    fills = []
    for png, value in grabs:
        fill = status_bar_fill(png)
        j.check(fill is not None, f"{os.path.basename(png)} (at {value}%): the status bar's progress bar is empty")
        fills.append((fill, value))
        j.note(f"{os.path.basename(png)} at {value}%: the status bar's fill spans columns {fill}")
    after = os.path.join(OUT, "xml_progress_after.png")
    gui_journey.grab_window(after)
    j.check(status_bar_fill(after) is None, f"after the run the status bar still shows a fill {status_bar_fill(after)}")
    if all(fill is not None for fill, _ in fills):
        (left0, right0), value0 = fills[0]
        (left1, right1), value1 = fills[1]
        ratio = (right1 - left0 + 1) / (right0 - left0 + 1)
        j.note(f"fill ratio {ratio:.3f} for the progress ratio {value1 / value0:.3f}")
        j.check(left0 == left1 and abs(ratio - value1 / value0) < 0.1,
                f"the fill grew by {ratio:.3f}, the progress by {value1 / value0:.3f}")


gui_journey.Journey().check_now(checks)
