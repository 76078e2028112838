"""Renders the PatchId of a partition (patches.vtp from `harmonic-transfer parameterize`) to a PNG.

    xvfb-run -a pvpython --force-offscreen-rendering scripts/render_patches.py PNG PATCHES.vtp [TITLE [WxH]]

Two views of the same surface: from the front-left-top corner of the partition's frame
(u + v + w, with w up) and from the back-right-bottom corner (-u - v - w), so that all six
patches are seen. The frame is read from the field data (PartitionFrame), so a rotated
shape is seen the way its frame sees it. Colours: front red, back yellow, left green,
right cyan, top blue, bottom magenta.
"""
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, CreateLayout, CreateView,
                             GetColorTransferFunction, GetScalarBar, OpenDataFile, Render,
                             SaveScreenshot, Show, Text)

png, path = sys.argv[1], sys.argv[2]
title = sys.argv[3] if len(sys.argv) > 3 else path
resolution = [int(x) for x in sys.argv[4].split("x")] if len(sys.argv) > 4 else [1000, 460]
patches = OpenDataFile(path)
patches.UpdatePipeline()
data = servermanager.Fetch(patches)
fields = data.GetFieldData()
frame = fields.GetArray("PartitionFrame")
u, v, w = ([frame.GetComponent(0, 3 * r + c) for c in range(3)] for r in range(3)) if frame else (
    [1, 0, 0], [0, 1, 0], [0, 0, 1])


def field_text(name):
    array = fields.GetAbstractArray(name)
    return array.GetVariantValue(0).ToString() if array is not None else "?"


bounds = data.GetBounds()
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
center = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]

lut = GetColorTransferFunction("PatchId")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0", "front", "1", "back", "2", "left", "3", "right", "4", "top", "5", "bottom"]
lut.IndexedColors = [0.89, 0.10, 0.11, 1.00, 0.85, 0.20, 0.20, 0.70, 0.25, 0.30, 0.85, 0.90,
                     0.15, 0.35, 0.85, 0.80, 0.35, 0.80]

layout = CreateLayout("patches")
layout.SplitHorizontal(0, 0.5)
views = []
for index, sign in enumerate((1, -1)):
    view = CreateView("RenderView")
    layout.AssignView(1 + index, view)
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 1
    display = Show(patches, view)
    ColorBy(display, ("CELLS", "PatchId"))
    display.SetScalarBarVisibility(view, index == 1)
    direction = [sign * (u[k] + v[k] + 0.8 * w[k]) for k in range(3)]
    norm = sum(d * d for d in direction) ** 0.5
    view.CameraFocalPoint = center
    view.CameraPosition = [center[k] + 2.6 * size * direction[k] / norm for k in range(3)]
    view.CameraViewUp = w
    view.CameraParallelProjection = 0
    text = Text(Text=(f"{title}: front, left, top side" if sign > 0 else "back, right, bottom side"))
    text_display = Show(text, view)
    text_display.FontSize = 13
    text_display.Color = [0, 0, 0]
    views.append(view)
bar = GetScalarBar(lut, views[1])
bar.Title = "PatchId"
bar.ComponentTitle = ""
bar.LabelColor = [0, 0, 0]
bar.TitleColor = [0, 0, 0]
bar.WindowLocation = "Upper Right Corner"
bar.ScalarBarLength = 0.3
bar.TitleFontSize = 10
bar.LabelFontSize = 10
caption = Text(Text=f"{field_text('PartitionMethod')}, fidelity {float(field_text('PartitionFidelity')):.3f}, "
                    f"{field_text('LayoutBorderEdges')} border edges")
caption_display = Show(caption, views[0])
caption_display.WindowLocation = "Lower Left Corner"
caption_display.FontSize = 12
caption_display.Color = [0, 0, 0]
for view in views:
    Render(view)
SaveScreenshot(png, layout, ImageResolution=resolution)
print("render: wrote", png)
