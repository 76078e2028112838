"""pvbatch --symmetric, serial or under mpiexec: the parameterization filters on each rank.

Writes OUT/rank<R>_of<N>.json with, for each output, the local piece's point and cell counts
and the ranges of u, v, w; run_parallel_test.sh compares the parallel ranks with the serial
run. Inputs: Data/blob.vtp (an XML reader: one piece, read by rank 0) and a Sphere source
(distributed: each rank generates its own piece of the surface)."""
import json
import os
import sys

from paraview import simple
from paraview import servermanager as sm

plugin, data, out = sys.argv[1:4]
simple.LoadPlugin(plugin, ns=vars(simple))
pm = sm.vtkProcessModule.GetProcessModule()
rank, size = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()


def parameterize(surface):
    tets = simple.HTTetrahedralize(Input=surface, TargetVertices=2500)
    patches = simple.HTBoundaryPartition(Input=tets)
    forms = simple.HTHarmonicForms(Input=simple.OutputPort(patches, 0))
    cuboid = simple.HTCuboidMap(Input=forms)
    checker = simple.HTCheckerboard(Input=simple.OutputPort(cuboid, 0), Cells=4)
    hexes = simple.HTHexMesh(Input=simple.OutputPort(cuboid, 0), Dimensions=[5, 5, 5])
    return {"tets": (tets, 0), "boundary": (tets, 1), "cuboid": (cuboid, 0), "checkerboard": (checker, 0),
            "hex": (hexes, 0)}


def local(proxy, port=0):
    """This rank's piece of proxy's output (symmetric mode: every rank has its objects)."""
    proxy.UpdatePipeline()
    data = proxy.GetClientSideObject().GetOutputDataObject(port)
    entry = {"points": data.GetNumberOfPoints(), "cells": data.GetNumberOfCells()}
    for name in ("u", "v", "w", "Checkerboard"):
        array = data.GetPointData().GetArray(name)
        if array is not None and array.GetNumberOfTuples() > 0:
            entry[name] = list(array.GetRange(0))
    return entry


result = {"rank": rank, "size": size}
blob = simple.XMLPolyDataReader(FileName=[os.path.join(data, "blob.vtp")])
sphere = simple.Sphere(ThetaResolution=32, PhiResolution=16)
for name, surface in (("blob", blob), ("sphere", sphere)):
    surface.UpdatePipeline()
    result[name + "_input_points"] = surface.GetClientSideObject().GetOutputDataObject(0).GetNumberOfPoints()
    for stage, (proxy, port) in parameterize(surface).items():
        result[name + "_" + stage] = local(proxy, port)
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, f"rank{rank}_of{size}.json"), "w") as f:
    json.dump(result, f, indent=1)
print(f"rank {rank} of {size}: done")
