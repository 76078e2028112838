"""The demo pipeline of the plugin, built from its proxies as in the GUI's menus.

    xvfb-run -a pvpython --force-offscreen-rendering examples/demo_pipeline.py \
        --plugin build/lib/paraview-plugins/HarmonicTransfer/HarmonicTransfer.so \
        --screenshot out/demo.png [--save-state out/demo.pvsm]

Data/sphere.vtp and Data/blob.vtp -> HT Tetrahedralize -> HT Boundary Partition ->
HT Harmonic Forms -> HT Cuboid Map, each; HT Checkerboard on the blob and a slice of it;
Data/knot.vtp carried from the sphere into the blob (HT Structure Transfer) and HT Morph
between the two. The render view shows, left to right, the morph half-way (the solid's
boundary and the moving knot), the blob's checkerboard slice, and the blob's cuboid.
examples/demo_pipeline.pvsm is this pipeline saved as a ParaView state
(`--save-state examples/demo_pipeline.pvsm`; the data paths are written relative to the
state file's folder).
"""
import argparse
import os
import sys

from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import ht_presets  # noqa: E402


def parameterize(name, surface, vertices):
    tets = simple.HTTetrahedralize(registrationName=name + " tets", Input=surface, TargetVertices=vertices)
    patches = simple.HTBoundaryPartition(registrationName=name + " partition", Input=tets)
    forms = simple.HTHarmonicForms(registrationName=name + " forms", Input=simple.OutputPort(patches, 0))
    return simple.HTCuboidMap(registrationName=name + " cuboid map", Input=forms)


def build(data, vertices, view_size=(1200, 450)):
    """Creates the pipeline and the view; returns the view."""
    sphere = simple.XMLPolyDataReader(registrationName="sphere.vtp", FileName=[os.path.join(data, "sphere.vtp")])
    blob = simple.XMLPolyDataReader(registrationName="blob.vtp", FileName=[os.path.join(data, "blob.vtp")])
    knot = simple.XMLPolyDataReader(registrationName="knot.vtp", FileName=[os.path.join(data, "knot.vtp")])
    source = parameterize("sphere", sphere, vertices)
    target = parameterize("blob", blob, vertices)
    checker = simple.HTCheckerboard(registrationName="blob checkerboard", Input=simple.OutputPort(target, 0), Cells=6)
    transfer = simple.HTStructureTransfer(registrationName="knot transfer", Source=simple.OutputPort(source, 0),
                                          Target=simple.OutputPort(target, 0), Structure=knot)
    morph = simple.HTMorph(registrationName="morph", Source=simple.OutputPort(source, 0),
                           Target=simple.OutputPort(target, 0), Structure=transfer, NumberOfFrames=11)

    view = simple.CreateView("RenderView")
    # pvpython puts no view in a layout by itself; without one the saved state loads in the
    # GUI with its view nowhere on screen.
    simple.AssignViewToLayout(view)
    view.ViewSize = list(view_size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    simple.SetActiveView(view)

    boundary = simple.Show(simple.OutputPort(morph, 1), view)
    simple.ColorBy(boundary, None)
    boundary.Opacity = 0.25
    inner = simple.Show(simple.OutputPort(morph, 2), view)
    simple.ColorBy(inner, ("POINTS", "ArapEnergy"))
    simple.GetColorTransferFunction("ArapEnergy").ApplyPreset("Inferno (matplotlib)", True)

    moved = simple.Transform(registrationName="checkerboard moved", Input=checker)
    moved.Transform.Translate = [3.4, 0.0, 0.0]
    cut = simple.Slice(registrationName="checkerboard slice", Input=moved)
    cut.SliceType.Origin = [3.4, 0.0, 0.0]
    cut.SliceType.Normal = [0.0, 0.3, 1.0]
    ht_presets.color_by_checkerboard(simple.Show(cut, view), cells=True)
    outline = simple.Show(moved, view)
    outline.SetRepresentationType("Feature Edges")
    simple.ColorBy(outline, None)
    outline.AmbientColor = outline.DiffuseColor = [0.5, 0.5, 0.5]

    box = simple.Transform(registrationName="cuboid moved", Input=simple.OutputPort(target, 1))
    box.Transform.Translate = [6.0, -0.5, -0.5]
    cuboid = simple.Show(box, view)
    simple.ColorBy(cuboid, ("POINTS", "w"))
    simple.GetColorTransferFunction("w").ApplyPreset("Viridis (matplotlib)", True)

    scene = simple.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = 0.5
    view.CameraPosition = [3.2, -7.0, 6.5]
    view.CameraFocalPoint = [3.2, 0.0, 0.0]
    view.CameraViewUp = [0, 0, 1]
    simple.ResetCamera(view)
    simple.GetActiveCamera().Zoom(2.2)
    return view


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", default=os.path.join(HERE, "..", "Data"))
    parser.add_argument("--vertices", type=int, default=4000)
    parser.add_argument("--screenshot")
    parser.add_argument("--save-state")
    args = parser.parse_args()
    simple.LoadPlugin(args.plugin, ns=vars(simple))
    view = build(os.path.abspath(args.data), args.vertices)
    simple.Render(view)
    if args.screenshot:
        os.makedirs(os.path.dirname(os.path.abspath(args.screenshot)), exist_ok=True)
        simple.SaveScreenshot(args.screenshot, view, ImageResolution=list(view.ViewSize))
        print("demo: wrote", args.screenshot)
    if args.save_state:
        simple.SaveState(args.save_state)
        make_paths_relative(args.save_state, os.path.abspath(args.data))
        print("demo: wrote", args.save_state)


def make_paths_relative(state, data):
    """The state's data paths relative to the state file's folder, so the file works from
    any checkout (ParaView's own state keeps absolute paths)."""
    relative = os.path.relpath(data, os.path.dirname(os.path.abspath(state)))
    with open(state) as f:
        text = f.read()
    text = text.replace('value="' + data + os.sep, 'value="' + relative + "/")
    with open(state, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
