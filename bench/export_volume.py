#!/usr/bin/env python3
"""Writes the tet mesh and patch masks of a parameterize volume.vtu as the binary file that
solver_bench --volume reads, so the solver timings run on the pipeline's own mesh and
partition without TetGen or the partition in every run:
    /usr/bin/python3 bench/export_volume.py DIR/volume.vtu mesh.bin
Layout (little endian): int64 #V, int64 #T, #V*3 float64 points (row major), #T*4 int32
tets, #V uint8 PatchMask."""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

if len(sys.argv) != 3:
    sys.exit("usage: export_volume.py volume.vtu mesh.bin")
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
points = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int32)
offsets = vtk_to_numpy(grid.GetCells().GetOffsetsArray())
if not np.all(np.diff(offsets) == 4):
    sys.exit("export_volume.py: the grid has cells other than tetrahedra")
masks = grid.GetPointData().GetArray("PatchMask")
if masks is None:
    sys.exit("export_volume.py: no PatchMask point array")
masks = vtk_to_numpy(masks).astype(np.uint8)
with open(sys.argv[2], "wb") as out:
    np.array([points.shape[0], cells.size // 4], dtype="<i8").tofile(out)
    points.astype("<f8").tofile(out)
    cells.astype("<i4").tofile(out)
    masks.tofile(out)
print(f"{points.shape[0]} vertices, {cells.size // 4} tets -> {sys.argv[2]}")
