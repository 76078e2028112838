#!/usr/bin/env bash
# harmonic-transfer parameterize on bunny, with the map optimization (the default) and
# without it (--no-bijectivity-repair, the same as --map harmonic): the boundary comes out
# one to one onto the cuboid's surface, fixed coordinates stay on their faces, and the
# folds go (docs/decisions.md section 25). bijective is true exactly when no tet is
# inverted, flat or numerically flat and no vertex is outside the cuboid.
set -eu
cli="$1"
data="$2"
if [ ! -f "$data/bunny.obj" ]; then
  echo "skipped: the shared data folder is absent ($data)"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" parameterize --input "$data/bunny.obj" --output "$out/plain" --no-bijectivity-repair
"$cli" parameterize --input "$data/bunny.obj" --output "$out/repaired"
/usr/bin/python3 - "$out/plain/report.json" "$out/repaired/report.json" "$out/repaired/volume.vtu" <<'PY'
import json, sys
plain = json.load(open(sys.argv[1]))
r = json.load(open(sys.argv[2]))
assert not plain["repair_applied"], "no repair without the flag"
assert r["repair_applied"], r
before, after = r["inverted_before_repair"], r["inverted_tetrahedra"]
assert before == plain["inverted_tetrahedra"], (before, plain["inverted_tetrahedra"])
assert before > 0, "bunny's harmonic map folds: nothing to test otherwise"
assert r["folded_boundary_before_repair"] > 0 and r["folded_boundary_after_repair"] == 0, r
assert after <= before / 10, f"the repair removed too little: {before} -> {after}"
assert r["bijective"] == (after == 0 and r["outside_cuboid"] == 0 and r["flat_tetrahedra"] == 0
                          and r["numerically_flat"] == 0), r
assert plain["bijective"] == (plain["inverted_tetrahedra"] == 0 and plain["outside_cuboid"] == 0 and
                              plain["flat_tetrahedra"] == 0 and plain["numerically_flat"] == 0), plain
assert plain["numerically_flat"] > 0 and not plain["bijective"], "bunny's harmonic map is squeezed flat"
assert r["outside_cuboid"] <= r["outside_cuboid_before_repair"] + 10, r
print(f"inverted {before} -> {after}, folded boundary {r['folded_boundary_before_repair']} -> 0, "
      f"outside {r['outside_cuboid_before_repair']} -> {r['outside_cuboid']}, repair {r['timings_s']['repair']:.2f} s")
PY
# Patch vertices on their faces exactly: every fixed coordinate is 0 or its scale.
/usr/bin/python3 - "$out/repaired/volume.vtu" "$out/repaired/report.json" <<'PY'
import json, sys
sys.path[:0] = []
try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError:
    print("vtk python modules absent: face check skipped"); sys.exit(0)
import numpy as np
reader = vtkXMLUnstructuredGridReader(); reader.SetFileName(sys.argv[1]); reader.Update()
g = reader.GetOutput()
masks = vtk_to_numpy(g.GetPointData().GetArray("PatchMask")).astype(int)
p = vtk_to_numpy(g.GetPointData().GetArray("ParameterCoordinates"))
scales = json.load(open(sys.argv[2]))["scales"]
off = 0
for k in range(3):
    top = p[(masks >> (2 * k)) & 1 == 1, k]
    bottom = p[(masks >> (2 * k + 1)) & 1 == 1, k]
    # One value per face (the report's scales are printed rounded).
    off += int(np.sum(top != top[0])) + int(np.sum(bottom != 0.0))
    assert abs(top[0] - scales[k]) <= 1e-9 * scales[k], (k, top[0], scales[k])
assert off == 0, f"{off} fixed coordinates off their faces"
print("fixed coordinates exact")
PY
