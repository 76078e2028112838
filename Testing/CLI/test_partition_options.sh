#!/usr/bin/env bash
# harmonic-transfer parameterize's partition options on a subdivided box 3 x 1 x 2:
#   --frame-rotation gives a rotated box the labels of the unrotated one (read back from
#   the patch areas and the fidelity in report.json), --frame world does not;
#   --locked-patches (.txt and a surface with LockedPatchId) keeps the locked labels exactly
#   (read back from patches.vtp); report.json carries the partition's quality figures.
set -eu
cli="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$work" <<'PY'
import math, sys
import numpy as np
work = sys.argv[1]
n, size = 6, (3.0, 1.0, 2.0)
index, points, faces, face_of = {}, [], [], []
def vertex(g):
    if g not in index:
        index[g] = len(points)
        points.append([g[k] * size[k] / n for k in range(3)])
    return index[g]
for axis in range(3):
    for side in (0, n):
        for i in range(n):
            for j in range(n):
                sq = []
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    g = [0, 0, 0]
                    g[axis], g[(axis + 1) % 3], g[(axis + 2) % 3] = side, i + di, j + dj
                    sq.append(vertex(tuple(g)))
                if side:
                    faces += [(sq[0], sq[1], sq[2]), (sq[0], sq[2], sq[3])]
                else:
                    faces += [(sq[0], sq[2], sq[1]), (sq[0], sq[3], sq[2])]
                face_of += [2 * axis + (0 if side else 1)] * 2
P = np.array(points)
def rot(axis, degrees):
    a = math.radians(degrees); c, s = math.cos(a), math.sin(a)
    m = np.eye(3); i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m
# ParaView's Transform with Rotate = (100, -35, 60): Rz Rx Ry.
R = rot(2, 60) @ rot(0, 100) @ rot(1, -35)
def write(name, pts):
    with open(f"{work}/{name}", "w") as f:
        for p in pts:
            f.write("v %.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            f.write("f %d %d %d\n" % tuple(k + 1 for k in t))
write("box.obj", P)
write("rotated.obj", P @ R.T)
# Locks: the front squares along the top edge -> top (4), everything else free.
locked = []
for t, face in zip(faces, face_of):
    c = P[list(t)].mean(axis=0)
    locked.append(4 if face == 0 and c[2] > size[2] * (1 - 1 / n) else -1)
with open(f"{work}/locked.txt", "w") as f:
    f.write("\n".join(map(str, locked)) + "\n")
with open(f"{work}/short.txt", "w") as f:
    f.write("\n".join(map(str, locked[:-1])) + "\n")
with open(f"{work}/seven.txt", "w") as f:
    f.write("\n".join(map(str, [7] + locked[1:])) + "\n")
# The same locks as a surface with a LockedPatchId cell array.
import vtk
poly = vtk.vtkPolyData()
pts = vtk.vtkPoints()
for p in P:
    pts.InsertNextPoint(*p)
cells = vtk.vtkCellArray()
for t in faces:
    cells.InsertNextCell(3, t)
poly.SetPoints(pts)
poly.SetPolys(cells)
array = vtk.vtkIntArray()
array.SetName("LockedPatchId")
for v in locked:
    array.InsertNextValue(v)
poly.GetCellData().AddArray(array)
w = vtk.vtkXMLPolyDataWriter()
w.SetFileName(f"{work}/locked.vtp")
w.SetInputData(poly)
w.Write()
PY

"$cli" parameterize --input "$work/rotated.obj" --frame rotation --frame-rotation 100,-35,60 \
  --output "$work/explicit" >/dev/null
"$cli" parameterize --input "$work/rotated.obj" --frame-rotation 100,-35,60 --output "$work/implied" >/dev/null
"$cli" parameterize --input "$work/rotated.obj" --frame world --output "$work/world" >/dev/null
"$cli" parameterize --input "$work/box.obj" --frame world --locked-patches "$work/locked.txt" \
  --output "$work/locked-txt" >/dev/null
"$cli" parameterize --input "$work/box.obj" --frame world --locked-patches "$work/locked.vtp" \
  --output "$work/locked-vtp" >/dev/null
"$cli" parameterize --input "$work/rotated.obj" --frame search --output "$work/search" >/dev/null
"$cli" parameterize --input "$work/box.obj" --frame search --locked-patches "$work/locked.vtp" \
  --output "$work/locked-search" >/dev/null

/usr/bin/python3 - "$work" <<'PY'
import json, sys
import vtk
work = sys.argv[1]
def report(name):
    return json.load(open(f"{work}/{name}/report.json"))
rules = ["labels", "closed_manifold", "six_patches", "connected", "disks",
         "three_patches_at_most", "opposites_apart", "four_neighbours", "eight_corners"]
areas = [2.0, 2.0, 6.0, 6.0, 3.0, 3.0]  # front back left right top bottom of the 3 x 1 x 2 box
for name in ("explicit", "implied"):
    p = report(name)["partition"]
    assert p["valid"] and all(p["rules"][r] for r in rules), p
    assert abs(p["fidelity"]) < 1e-9, p["fidelity"]
    assert all(abs(a - b) < 1e-9 for a, b in zip(p["patch_area"], areas)), p["patch_area"]
    assert p["border_edges"] == 12 * 6 and p["corners"] == 8, p
    assert p["method"], p
    assert len(p["frame"]) == 9
    print(f"ok   {name} rotation: areas {p['patch_area']}, fidelity {p['fidelity']:.2e}, method {p['method']}")
w = report("world")["partition"]
assert w["valid"]
assert w["fidelity"] > 0.05 or any(abs(a - b) > 1e-3 for a, b in zip(w["patch_area"], areas)), w
print(f"ok   world frame on the rotated box: fidelity {w['fidelity']:.3f}, areas {[round(a, 3) for a in w['patch_area']]}")
# --frame search on the rotated box: twelve candidates scored; the box's own (principal)
# frame folds nothing and follows the normals exactly, so it wins.
s = report("search")
p, fs = s["partition"], s["partition"]["frame_search"]
assert len(fs["turns_deg"]) == 36 and len(fs["inverted_plus_outside_before_repair"]) == 12, fs
assert fs["turns_deg"][:3] == [0, 0, 0] and fs["choice"] == 0, fs
assert fs["inverted_plus_outside_before_repair"][0] == 0, fs
assert abs(p["fidelity"]) < 1e-9 and s["inverted_tetrahedra"] == 0, (p["fidelity"], s["inverted_tetrahedra"])
assert "frame_search" not in report("world")["partition"]
print(f"ok   frame search on the rotated box: choice {fs['choice']}, scores {fs['inverted_plus_outside_before_repair']}")

locked = [int(x) for x in open(f"{work}/locked.txt").read().split()]
source = vtk.vtkOBJReader()
source.SetFileName(f"{work}/box.obj")
source.Update()
surface = source.GetOutput()
locator = vtk.vtkStaticCellLocator()
locator.SetDataSet(surface)
locator.BuildLocator()
for name in ("locked-txt", "locked-vtp", "locked-search"):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(f"{work}/{name}/patches.vtp")
    reader.Update()
    patches = reader.GetOutput()
    ids = patches.GetCellData().GetArray("PatchId")
    seen = broken = 0
    for f in range(patches.GetNumberOfCells()):
        cell = patches.GetCell(f)
        c = [sum(patches.GetPoint(cell.GetPointId(k))[d] for k in range(3)) / 3 for d in range(3)]
        closest, cellId, subId, dist2 = [0.0] * 3, vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
        locator.FindClosestPoint(c, closest, cellId, subId, dist2)
        lock = locked[int(cellId)]
        if lock >= 0:
            seen += 1
            broken += int(ids.GetValue(f)) != lock
    p = report(name)["partition"]
    assert seen >= sum(1 for x in locked if x >= 0), seen
    assert broken == 0, f"{name}: {broken} locked triangles changed"
    assert p["valid"] and p["locked_triangles"] == seen, (p, seen)
    print(f"ok   {name}: {seen} locked triangles kept, method {p['method']}")
PY

expect_failure() { # name, expected text in stderr, command...
  local name="$1" pattern="$2"
  shift 2
  if "$@" --output "$work/fail-$name" >"$work/stdout" 2>"$work/stderr"; then
    echo "FAIL $name: exit status 0"; exit 1
  fi
  grep -qF -- "$pattern" "$work/stderr" || { echo "FAIL $name: stderr lacks '$pattern':"; cat "$work/stderr"; exit 1; }
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || { echo "FAIL $name: more than one line:"; cat "$work/stderr"; exit 1; }
  [ ! -e "$work/fail-$name/report.json" ] || { echo "FAIL $name: wrote a report"; exit 1; }
  echo "ok   $name: $(cat "$work/stderr")"
}
expect_failure locked_short "the --locked-patches file has 431 labels for 432 input cells" \
  "$cli" parameterize --input "$work/box.obj" --locked-patches "$work/short.txt"
expect_failure locked_seven "the locked label array 'LockedPatchId' has the value 7 on cell 0, expected -1 (free) or 0..5" \
  "$cli" parameterize --input "$work/box.obj" --locked-patches "$work/seven.txt"
expect_failure rotation_missing "--frame rotation needs --frame-rotation" \
  "$cli" parameterize --input "$work/box.obj" --frame rotation
expect_failure rotation_bad "--frame-rotation expects three angles" \
  "$cli" parameterize --input "$work/box.obj" --frame-rotation 10,20
expect_failure rotation_world "--frame-rotation goes with --frame rotation" \
  "$cli" parameterize --input "$work/box.obj" --frame world --frame-rotation 10,20,30
expect_failure frame_name "--frame must be 'principal', 'world', 'rotation' or 'search'" \
  "$cli" parameterize --input "$work/box.obj" --frame tilted
expect_failure both_labels "exclude each other" \
  "$cli" parameterize --input "$work/box.obj" --patches "$work/locked.txt" --locked-patches "$work/locked.txt"
