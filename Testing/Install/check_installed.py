"""Run by test_install_tree.sh in pvpython. `module`: the installed harmonictransfer
package imports and runs a filter; `plugin`: the installed plugin loads and makes a proxy.
Either way our libraries must come from HT_PREFIX."""
import os
import sys

prefix = os.path.realpath(os.environ["HT_PREFIX"])
failures = []


def check_loaded_from_prefix(names):
    with open("/proc/self/maps") as maps:
        paths = {line.split()[-1] for line in maps if "/lib" in line}
    for name in names:
        loaded = sorted(p for p in paths if os.path.basename(p).startswith(name))
        if not loaded:
            failures.append(f"{name} is not loaded")
        for path in loaded:
            if not os.path.realpath(path).startswith(prefix + os.sep):
                failures.append(f"{name} loaded from {path}, outside {prefix}")


mode = sys.argv[1]
if mode == "module":
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    import harmonictransfer

    if not os.path.realpath(harmonictransfer.__file__).startswith(prefix + os.sep):
        failures.append(f"harmonictransfer imported from {harmonictransfer.__file__}")
    sphere = vtkSphereSource()
    tetrahedralize = harmonictransfer.vtkHTTetrahedralize()
    tetrahedralize.SetInputConnection(sphere.GetOutputPort())
    tetrahedralize.SetTargetVertices(300)
    tetrahedralize.Update()
    cells = tetrahedralize.GetOutput().GetNumberOfCells()
    print(f"vtkHTTetrahedralize: {cells} tetrahedra")
    if cells == 0:
        failures.append("vtkHTTetrahedralize made no tetrahedra")
    check_loaded_from_prefix(["libHarmonicTransferCore.so", "libHarmonicTransferFilters.so"])
elif mode == "plugin":
    from paraview.simple import *  # noqa: F401,F403

    LoadPlugin(os.environ["HT_PLUGIN"], ns=globals())  # noqa: F405
    source = Sphere(ThetaResolution=16, PhiResolution=8)  # noqa: F405
    tets = HTTetrahedralize(Input=source, TargetVertices=300)  # noqa: F405
    tets.UpdatePipeline()
    cells = tets.GetDataInformation().GetNumberOfCells()
    print(f"HTTetrahedralize proxy: {cells} tetrahedra")
    if cells == 0:
        failures.append("HTTetrahedralize made no tetrahedra")
    check_loaded_from_prefix(["HarmonicTransfer.so", "libHarmonicTransferCore.so",
                              "libHarmonicTransferFilters.so"])
else:
    failures.append(f"unknown mode {mode}")

if failures:
    print("FAILED:", "; ".join(failures))
    sys.exit(1)
print(mode, "ok")
