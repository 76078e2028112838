"""The hex mesh (vtkHTHexMesh, defaults: padding and optimization on) at N^3 on
parameterized volumes: one markdown row per volume for BENCHMARKS.md, "Hex mesh":
mesh, hexes, inverted before / after the optimization, min scaled Jacobian before /
after, Newton steps, the filter's seconds. The count after is recounted here with
vtkMeshQuality (as ../shared/measure/check_hex.py does).
    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/hex_mesh.py N NAME=DIR/volume.vtu ...
"""
import sys
import time

import harmonictransfer as ht
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def main():
    n = int(sys.argv[1])
    print("| mesh | hexes | inverted before | inverted after | min scaled Jacobian before | after | Newton steps | seconds |")
    print("|---|---|---|---|---|---|---|---|")
    for item in sys.argv[2:]:
        name, path = item.split("=", 1)
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        hexes = ht.vtkHTHexMesh()
        hexes.SetInputData(reader.GetOutput())
        hexes.SetDimensions(n, n, n)
        start = time.perf_counter()
        hexes.Update()
        seconds = time.perf_counter() - start
        out = hexes.GetOutput()
        quality = vtkMeshQuality()
        quality.SetInputData(out)
        quality.SetHexQualityMeasureToScaledJacobian()
        quality.Update()
        sj = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality")).astype(float)
        print(f"| {name} | {len(sj)} | {int(field(out, 'InvertedHexahedraBefore'))} | {int((sj <= 0).sum())} | "
              f"{field(out, 'MinScaledJacobianBefore'):.3f} | {sj.min():.3f} | "
              f"{int(field(out, 'OptimizationIterations'))} | {seconds:.1f} |", flush=True)


if __name__ == "__main__":
    main()
