"""Writes the map of `harmonic-transfer parameterize --output DIR` as a raw dump for
TestTetFlips' TetFlipsResidues test: the source mesh of DIR/volume.vtu (points, tets)
with its PatchMask and ParameterCoordinates arrays (DIR/cuboid.vtu is the same mesh with
the parameter positions as points).

usage: /usr/bin/python3 dump_cuboid.py DIR/volume.vtu OUT.bin
format (little endian): b"HTFLIPS1", int64 V, int64 T, V*3 float64 points,
T*4 int32 tets, V uint8 masks, V*3 float64 parameter positions.
"""
import struct
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main(source, target):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(source)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        sys.exit(f"dump_cuboid: {source} has no cells")
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype("<f8")
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if not np.all(types == vtk.VTK_TETRA):
        sys.exit(f"dump_cuboid: {source} has cells that are not tetrahedra")
    tets = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4).astype("<i4")
    data = grid.GetPointData()
    for name in ("PatchMask", "ParameterCoordinates"):
        if data.GetArray(name) is None:
            sys.exit(f"dump_cuboid: {source} has no '{name}' point array")
    masks = vtk_to_numpy(data.GetArray("PatchMask")).astype("u1")
    parameter = vtk_to_numpy(data.GetArray("ParameterCoordinates")).astype("<f8")
    with open(target, "wb") as out:
        out.write(b"HTFLIPS1")
        out.write(struct.pack("<qq", len(points), len(tets)))
        for array in (points, tets, masks, parameter):
            out.write(np.ascontiguousarray(array).tobytes())


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
