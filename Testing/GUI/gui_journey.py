"""What the GUI journeys (Testing/GUI/journey_*.py, run inside the real ParaView application
by run_gui_test.sh) share: the result file, the checks of a screenshot, a grab of the whole
application window, and the plugin's menu category.

A journey records failures with check() and figures with note(); Journey.run() writes
HT_GUI_RESULT: "ok" and the notes, or the failures and the notes (paraview's exit status
does not tell)."""
import os
import time
import traceback

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

ROOT = os.environ["HT_SOURCE_DIR"]
DATA = os.path.join(ROOT, "Data")
OUT = os.path.dirname(os.environ["HT_GUI_RESULT"])
MENU_CATEGORY = "Harmonic Transfer"


class Journey:
    def __init__(self):
        self.failures = []
        self.notes = []
        self.start = time.time()

    def check(self, condition, message):
        if not condition:
            self.failures.append(message)
        return condition

    def note(self, text):
        self.notes.append(text)

    def write_result(self):
        """Writes HT_GUI_RESULT: "ok" and the notes, or the failures, "notes:" and the notes."""
        with open(os.environ["HT_GUI_RESULT"], "w") as result:
            lines = (["ok"] if not self.failures else self.failures + ["notes:"]) + self.notes
            result.write("\n".join(lines) + "\n")

    def check_now(self, body, window_png=None):
        """Runs body(self) at once, grabs the window into window_png and writes the result:
        for the checks that an XML test (run_xml_test.sh) runs in the GUI's Python shell
        after its clicks, while the application keeps playing the XML."""
        try:
            body(self)
        except Exception:  # report anything, then let the test fail
            self.failures.append(traceback.format_exc())
        if window_png:
            self.check(grab_window(window_png), "the application's window is not on the display")
        self.write_result()

    def run(self, body, window_png=None, when_shown=False):
        """Runs body(self), catching what the GUI's Python raises; with when_shown, only once
        the application's window is on the display. The script then returns, the
        application's event loop runs, and a repeating timer of the render view's Qt
        interactor grabs the window into window_png (grab_window) as soon as it is painted
        (some seconds after the start), writes the result and ends the application
        (run_gui_test.sh starts it without --exit, which would quit before the timer)."""
        def run_body():
            try:
                body(self)
            except Exception:  # report anything, then let the wrapper fail
                self.failures.append(traceback.format_exc())
            self.note(f"{time.time() - self.start:.1f} s in the GUI's Python")

        if not when_shown:
            run_body()
        state = {"ticks": 0, "body_run": not when_shown, "views_rendered": False}

        def write_result_and_quit():
            self.write_result()
            os._exit(0)

        def tick(*_):
            try:
                step()
            except Exception:  # a failure here must still end the application
                self.failures.append(traceback.format_exc())
                write_result_and_quit()

        def step():
            state["ticks"] += 1
            if state["ticks"] == 1 and when_shown:
                self.start = time.time()
            if (window_png or when_shown) and not window_shown() and state["ticks"] < 20:
                return  # not painted yet: wait for the next tick
            if not state["body_run"]:
                state["body_run"] = True
                run_body()
            if window_png and not state["views_rendered"]:
                # Render the views in the window (the screenshots rendered them at their own
                # sizes) and let Qt show them before the grab, at the next tick.
                state["views_rendered"] = True
                for view in simple.GetRenderViews():
                    simple.Render(view)
                return
            if window_png:
                self.check(grab_window(window_png), "the application's window never appeared on the display")
            write_result_and_quit()

        from paraview import simple
        views = simple.GetRenderViews()
        view = views[0] if views else simple.GetActiveViewOrCreate("RenderView")
        self._timer_observer = view.GetRenderWindow().GetInteractor().AddObserver("TimerEvent", tick)
        view.GetRenderWindow().GetInteractor().CreateRepeatingTimer(1000)


def read_png(path):
    """The RGB pixels of a PNG as an (ny, nx, 3) int array, top row first."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    if nx * ny <= 1:
        raise RuntimeError(f"{path} is not a readable PNG")
    channels = vtk_to_numpy(image.GetPointData().GetScalars())
    return channels[:, :3].astype(int).reshape(ny, nx, 3)[::-1]


# Colour classes of the pixels (rgb: (..., 3) int array), for "the expected colours are
# present" without depending on the exact shading.
def reddish(rgb):
    return (rgb[..., 0] > rgb[..., 2] + 60) & (rgb[..., 0] > rgb[..., 1] + 30)


def bluish(rgb):
    return (rgb[..., 2] > rgb[..., 0] + 60) & (rgb[..., 2] > rgb[..., 1] + 10)


def near(colour, tolerance=40):
    """A class of the pixels within tolerance (sum of |difference| in 0..255) of colour (0..1)."""
    target = numpy.array([int(255 * c) for c in colour])
    return lambda rgb: numpy.abs(rgb - target).sum(axis=-1) < tolerance


def check_screenshot(journey, png, expected, min_drawn=0.05, min_colours=50, background=(255, 255, 255)):
    """Checks the screenshot png: at least min_drawn of it differs from the background, it has
    min_colours distinct colours (background None: the top left pixel's colour), and each colour class of expected ({name: (class,
    min_fraction)}) covers min_fraction of the drawn pixels. Returns the pixels."""
    rgb = read_png(png)
    if background is None:  # the view's own background: the colour of the top left pixel
        background = rgb[0, 0]
    drawn = ~(rgb == background).all(axis=2)
    colours = len(numpy.unique(rgb[drawn].reshape(-1, 3), axis=0))
    name = os.path.basename(png)
    summary = [f"{name}: {drawn.mean():.1%} drawn, {colours} colours"]
    journey.check(drawn.mean() >= min_drawn and colours >= min_colours,
                  f"{name} is nearly blank: {drawn.mean():.1%} drawn, {colours} colours")
    for label, (pixels_of, min_fraction) in expected.items():
        fraction = float(pixels_of(rgb)[drawn].sum()) / max(int(drawn.sum()), 1)
        summary.append(f"{fraction:.1%} {label}")
        journey.check(fraction >= min_fraction,
                      f"{name}: {fraction:.2%} of the drawn pixels are {label}, expected >= {min_fraction:.0%}")
    journey.note(", ".join(summary))
    return rgb


def _display_image():
    from PIL import ImageGrab
    return ImageGrab.grab(xdisplay=os.environ.get("DISPLAY", ""))


def window_shown():
    """True once the X display (Xvfb, no window manager: black where no window is) shows
    something, i.e. the application's window is painted."""
    return max(high for _, high in _display_image().getextrema()) > 0


def grab_window(png):
    """Saves what the X display shows (the ParaView window under Xvfb) to png, for a person
    to look at: the menus, the pipeline browser and the status bar as a user sees them.
    False while the display is still black (the window not yet painted)."""
    image = _display_image()
    if max(high for _, high in image.getextrema()) == 0:
        return False
    image.save(png)
    return True


def check_menu_category(journey, simple, names):
    """Each proxy of names is a filter in the plugin's menu category with a help text."""
    from paraview import servermanager
    pxm = servermanager.ProxyManager()
    for name in names:
        if not journey.check(hasattr(simple, name), f"{name} is not available: the plugin did not auto-load"):
            continue
        prototype = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
        hints = prototype.GetHints() if prototype else None
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        category = menu.GetAttribute("category") if menu else None
        journey.check(category == MENU_CATEGORY, f"{name} is in menu category {category!r}")
        documentation = prototype.GetDocumentation() if prototype else None
        journey.check(documentation is not None and bool(documentation.GetShortHelp()), f"{name} has no help text")


def arrange_transfer_view(simple, view, target, field, hexes):
    """Journey 3's picture: the target's outline, the field transfer's slice beside it and
    the hex mesh beside that (shared by the scripted and the clicked journey)."""
    outline = simple.Show(target, view)
    outline.SetRepresentationType("Outline")
    simple.ColorBy(outline, None)
    outline.AmbientColor = outline.DiffuseColor = [0.5, 0.5, 0.5]
    shifted = simple.Transform(Input=field)
    shifted.Transform.Translate = [3.4, 0.0, 0.0]
    cut = simple.Slice(Input=shifted)
    cut.SliceType.Origin = [3.4, 0.0, 0.0]
    cut.SliceType.Normal = [0.0, 0.0, 1.0]
    simple.ColorBy(simple.Show(cut, view), ("POINTS", "Elevation"))
    simple.GetColorTransferFunction("Elevation").RescaleTransferFunction(0.0, 1.0)
    hex_shifted = simple.Transform(Input=hexes)
    hex_shifted.Transform.Translate = [6.8, 0.0, 0.0]
    hex_display = simple.Show(hex_shifted, view)
    hex_display.SetRepresentationType("Surface With Edges")
    simple.ColorBy(hex_display, ("CELLS", "ScaledJacobian"))
    simple.GetColorTransferFunction("ScaledJacobian").ApplyPreset("Viridis (matplotlib)", True)
