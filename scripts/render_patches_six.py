"""Renders the PatchId of a partition (patches.vtp) seen along +-u, +-v, +-w of its frame.

    xvfb-run -a pvpython --force-offscreen-rendering scripts/render_patches_six.py PNG PATCHES.vtp

Six parallel views, each looking at one face of the partition's frame (PartitionFrame in the
field data), so that every patch is seen from the side it should face. Colours as in
render_patches.py: front red, back yellow, left green, right cyan, top blue, bottom magenta.
"""
import sys
from paraview import servermanager
from paraview.simple import (ColorBy, CreateLayout, CreateView, GetColorTransferFunction,
                             OpenDataFile, SaveScreenshot, Show, Text)
png, path = sys.argv[1], sys.argv[2]
src = OpenDataFile(path); src.UpdatePipeline()
data = servermanager.Fetch(src)
fr = data.GetFieldData().GetArray("PartitionFrame")
F = [[fr.GetComponent(0, 3*r+c) for c in range(3)] for r in range(3)]
b = data.GetBounds(); size = max(b[1]-b[0], b[3]-b[2], b[5]-b[4]); center = [(b[2*k]+b[2*k+1])/2 for k in range(3)]
lut = GetColorTransferFunction("PatchId"); lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0","front","1","back","2","left","3","right","4","top","5","bottom"]
lut.IndexedColors = [0.89,0.10,0.11, 1.00,0.85,0.20, 0.20,0.70,0.25, 0.30,0.85,0.90, 0.15,0.35,0.85, 0.80,0.35,0.80]
layout = CreateLayout("six")
layout.SplitHorizontal(0, 0.333); layout.SplitHorizontal(2, 0.5)
for cell in (1, 5, 6): layout.SplitVertical(cell, 0.5)
cells = [3, 4, 11, 12, 13, 14]
names = ["+u (front)", "-u (back)", "+v (left)", "-v (right)", "+w (top)", "-w (bottom)"]
for i in range(6):
    axis, sign = i // 2, 1 if i % 2 == 0 else -1
    view = CreateView("RenderView"); layout.AssignView(cells[i], view)
    view.UseColorPaletteForBackground = 0; view.Background = [1,1,1]; view.OrientationAxesVisibility = 0
    d = Show(src, view); ColorBy(d, ("CELLS", "PatchId")); d.SetScalarBarVisibility(view, False)
    dirv = [sign*F[axis][k] for k in range(3)]
    up = F[(axis+2)%3] if axis != 2 else F[1]
    view.CameraFocalPoint = center; view.CameraPosition = [center[k]+3*size*dirv[k] for k in range(3)]
    view.CameraViewUp = up; view.CameraParallelProjection = 1; view.CameraParallelScale = 0.6*size
    t = Text(Text="seen from " + names[i]); td = Show(t, view); td.FontSize = 12; td.Color = [0,0,0]
layout.SetSize(1200, 800)
SaveScreenshot(png, layout, ImageResolution=[1200, 800])
print("wrote", png)
