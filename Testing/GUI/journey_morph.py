"""Journey 2 in the real ParaView application (run_gui_test.sh): load the demo state
examples/demo_pipeline.pvsm as File > Load State does with "Search files under specified
directory" = Data/ (the README's instructions), then play the morph with the animation
scene that the time toolbar's Play button drives. Checks the loaded pipeline, that every
time step of the morph was played, that the knot moves between the first and the last
frame (its bounds in the data, and the pixels of the view), and saves the first, middle and
last frames side by side.

The loading follows pqLoadStateReaction::loadState of ParaView 5.11: a LoadStateOptions
proxy, its DataDirectory preset to the state file's folder, PrepareToLoad, the proxy
initialized; the Load State Options dialog, shown because the state has data files, edits
this proxy's properties (set here by the same names and the text the dialog's combo box
shows); the views are removed; Load(); the first view made active. Not driven: the file dialog and the options
dialog's widgets themselves, and the GUI-only flags pqPVApplicationCore sets around Load()
(clearViewsForLoadingState, setLoadingState)."""
import os
import sys
import time

import numpy

sys.path.insert(0, os.environ["HT_GUI_DIR"])  # --script gives no __file__
import gui_journey  # noqa: E402
from gui_journey import OUT, ROOT, DATA, check_screenshot, read_png  # noqa: E402


def load_state_as_the_dialog_does(j, simple, state):
    """File > Load State, "Search files under specified directory" = Data/; False when the
    state could not be prepared."""
    from paraview import servermanager
    start = time.time()
    options = servermanager._getPyProxy(servermanager.ProxyManager().NewProxy("options", "LoadStateOptions"))
    options.DataDirectory = os.path.dirname(state)
    if not j.check(options.PrepareToLoad(state), f"LoadStateOptions cannot read {state}"):
        return False
    servermanager.ParaViewPipelineController().InitializeProxy(options)
    j.check(options.HasDataFiles(), "the state names no data files: the options dialog would not be shown")
    # The dialog's choice, by the text the user sees in its combo box.
    options.LoadStateDataFileOptions = "Search files under specified directory"
    j.check(options.GetProperty("LoadStateDataFileOptions").GetData() == "Search files under specified directory"
            and options.SMProxy.GetProperty("LoadStateDataFileOptions").GetElement(0) == options.SMProxy.USE_DATA_DIRECTORY,
            "the option 'Search files under specified directory' is not the data-directory mode")
    options.DataDirectory = DATA
    simple.RemoveViewsAndLayouts()
    j.check(options.Load(), "LoadStateOptions.Load() failed")
    if simple.GetRenderViews():  # the reaction's activateView(): the state saves no active view
        simple.SetActiveView(simple.GetRenderViews()[0])
    readers = [proxy for proxy in simple.GetSources().values() if proxy.GetXMLName() == "XMLPolyDataReader"]
    found = [os.path.realpath(proxy.FileName[0]) for proxy in readers]
    j.check(len(readers) == 3 and all(path.startswith(os.path.realpath(DATA) + os.sep) and os.path.isfile(path)
                                      for path in found),
            f"the readers' files were not found under Data/: {found}")
    sources = {name: proxy for (name, _), proxy in simple.GetSources().items()}
    j.note(f"state loaded in {time.time() - start:.1f} s, {len(sources)} sources")
    for name in ("blob cuboid map", "sphere cuboid map", "knot transfer", "morph", "blob checkerboard"):
        proxy = sources.get(name)
        if j.check(proxy is not None, f"no {name} in the loaded state"):
            j.check(proxy.GetDataInformation(0).GetNumberOfPoints() > 0, f"{name} is empty")
    return True


def journey(j):
    from paraview import simple
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    if not load_state_as_the_dialog_does(j, simple, os.path.join(ROOT, "examples", "demo_pipeline.pvsm")):
        return
    morph = simple.FindSource("morph")
    if not j.check(morph is not None, "no source 'morph' in the demo state"):
        return
    steps = list(morph.TimestepValues)
    j.check(len(steps) == 11, f"the morph has {len(steps)} time steps, 11 expected")
    views = simple.GetRenderViews()
    if not j.check(views, "the state made no render view"):
        return
    view = views[0]
    j.check(simple.GetLayout(view) is not None, "the state's render view is in no layout, so the window does not show it")
    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.PlayMode = "Snap To TimeSteps"
    scene.AnimationTime = steps[0]

    # What the Play button does: vtkSMAnimationScene::Play, one tick per time step, each
    # rendering the view; record the knot's bounds (the morph's Structure port) per tick.
    played = []

    def on_tick(caller, event):
        time = caller.GetSceneTime()
        played.append((time, morph.GetDataInformation(2).GetBounds()))

    observer = scene.GetClientSideObject().AddObserver("AnimationCueTickEvent", on_tick)
    scene.Play()
    scene.GetClientSideObject().RemoveObserver(observer)
    times = [round(t, 6) for t, _ in played]
    j.note(f"played {len(played)} ticks at times {times}")
    j.check(all(any(abs(s - t) < 1e-6 for t in times) for s in steps),
            f"Play did not visit every time step: {times} of {steps}")
    j.check(abs(simple.GetTimeKeeper().Time - steps[-1]) < 1e-9,
            f"after Play the time is {simple.GetTimeKeeper().Time}, not the last step {steps[-1]}")
    if played:
        first = numpy.array(played[0][1])
        last = numpy.array(played[-1][1])
        moved = float(numpy.abs(last - first).max())
        j.note(f"the knot's bounds moved by up to {moved:.3f} from the first to the last frame")
        j.check(moved > 0.05, f"the knot's bounds moved by only {moved:.4f} during the play")

    # The first, middle and last frames, side by side: the image of this journey.
    frames = []
    for index in (0, len(steps) // 2, len(steps) - 1):
        scene.AnimationTime = steps[index]
        png = os.path.join(OUT, f"morph_frame{index}.png")
        simple.SaveScreenshot(png, view, ImageResolution=[600, 225])
        frames.append(read_png(png))
    changed = float((numpy.abs(frames[0] - frames[-1]).sum(axis=2) > 30).mean())
    j.note(f"{changed:.1%} of the pixels differ between the first and the last frame")
    j.check(changed > 0.01, f"only {changed:.2%} of the pixels differ between the first and last frames")
    strip = numpy.concatenate(frames, axis=1)[::-1].astype(numpy.uint8)
    image = vtkImageData()
    image.SetDimensions(strip.shape[1], strip.shape[0], 1)
    image.GetPointData().SetScalars(numpy_to_vtk(strip.reshape(-1, 3).copy()))
    png = os.path.join(OUT, "morph_frames.png")
    writer = vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputData(image)
    writer.Write()
    # The demo colours the knot by ArapEnergy (Inferno: dark purple to yellow) and the slice
    # by the checkerboard preset (dark blue, light beige).
    dark, light = (0.125, 0.220, 0.376), (0.961, 0.871, 0.702)
    check_screenshot(j, png, {"checkerboard dark": (gui_journey.near(dark), 0.02),
                              "checkerboard light": (gui_journey.near(light), 0.02)})


gui_journey.Journey().run(journey, window_png=os.path.join(OUT, "morph_window.png"))
