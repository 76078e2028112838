"""Journey 2 in the real ParaView application (run_gui_test.sh): load the demo state
(examples/demo_pipeline.pvsm, data searched under Data/) and play the morph with the
animation scene that the time toolbar's Play button drives. Checks that every time step of
the morph was played, that the knot moves between the first and the last frame (its bounds
in the data, and the pixels of the view), and saves the first, middle and last frames side
by side."""
import os
import sys

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gui_journey  # noqa: E402
from gui_journey import OUT, ROOT, DATA, check_screenshot, read_png  # noqa: E402


def journey(j):
    from paraview import simple
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter

    simple.LoadState(os.path.join(ROOT, "examples", "demo_pipeline.pvsm"), data_directory=DATA)
    morph = simple.FindSource("morph")
    if not j.check(morph is not None, "no source 'morph' in the demo state"):
        return
    steps = list(morph.TimestepValues)
    j.check(len(steps) == 11, f"the morph has {len(steps)} time steps, 11 expected")
    view = simple.GetActiveView() or simple.GetRenderViews()[0]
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
