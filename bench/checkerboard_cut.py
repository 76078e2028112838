"""pvpython: the cost of HT Checkerboard's cut at the box borders (CutAtBorders) against
the per-tet colouring, on Data/blob.vtp parameterized with the harmonic map.

    PYTHONPATH=build/lib/python3/dist-packages pvpython bench/checkerboard_cut.py [--vertices N]
"""
import argparse
import os
import time

import harmonictransfer as ht
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--surface", default=os.path.join(os.path.dirname(__file__), "..", "Data", "blob.vtp"))
parser.add_argument("--vertices", type=int, default=1500)
args = parser.parse_args()

reader = vtkXMLPolyDataReader()
reader.SetFileName(args.surface)
tets = ht.vtkHTTetrahedralize()
tets.SetInputConnection(reader.GetOutputPort())
tets.SetTargetVertices(args.vertices)
patches = ht.vtkHTBoundaryPartition()
patches.SetInputConnection(tets.GetOutputPort())
forms = ht.vtkHTHarmonicForms()
forms.SetInputConnection(patches.GetOutputPort(0))
cuboid = ht.vtkHTCuboidMap()
cuboid.SetInputConnection(forms.GetOutputPort())
cuboid.SetEnforceBijectivity(0)
cuboid.Update()
for cells in (4, 8, 16):
    for cut in (0, 1):
        board = ht.vtkHTCheckerboard()
        board.SetInputConnection(cuboid.GetOutputPort())
        board.SetCells(cells)
        board.SetCutAtBorders(cut)
        start = time.time()
        board.Update()
        print(f"Cells {cells:2d}, CutAtBorders {cut}: {time.time() - start:5.2f} s, "
              f"{cuboid.GetOutput().GetNumberOfCells()} -> {board.GetOutput().GetNumberOfCells()} cells")
