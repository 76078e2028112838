#!/usr/bin/env bash
# harmonic-transfer parameterize on bunny writes the three files and a complete report.
set -eu
cli="$1"
data="$2"
if [ ! -f "$data/bunny.obj" ]; then
  echo "skipped: the shared data folder is absent ($data)"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" parameterize --input "$data/bunny.obj" --output "$out/bunny"
for f in volume.vtu cuboid.vtu patches.vtp report.json; do
  [ -s "$out/bunny/$f" ] || { echo "missing $f"; exit 1; }
done
/usr/bin/python3 - "$out/bunny/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
need = ["vertices", "tetrahedra", "boundary_triangles", "patch_triangle_counts", "inverted_tetrahedra",
        "min_jacobian", "scales", "u_range", "v_range", "w_range", "timings_s"]
missing = [k for k in need if k not in r]
assert not missing, f"report lacks {missing}"
timings = ["tetrahedralize", "partition", "partition_labelling", "partition_flat_split", "solve_u", "solve_v", "solve_w", "scale", "integrate", "total"]
assert all(k in r["timings_s"] for k in timings), r["timings_s"]
assert len(r["patch_triangle_counts"]) == 6 and all(c > 0 for c in r["patch_triangle_counts"])
assert sum(r["patch_triangle_counts"]) == r["boundary_triangles"]
assert len(r["scales"]) == 3 and all(c > 0 for c in r["scales"])
for k in ("u_range", "v_range", "w_range"):
    lo, hi = r[k]
    assert -1e-2 < lo <= 1e-9 and 1 - 1e-9 <= hi < 1 + 1e-2, (k, lo, hi)
assert r["vertices"] > 3485, "the surface's own vertices at least"
assert 0 < r["timings_s"]["partition_labelling"] <= r["timings_s"]["partition"]
p = r["partition"]
assert p["valid"] and all(p["rules"].values()) and len(p["rules"]) == 9, p
assert 0 < p["fidelity"] < 1 and p["border_edges"] > 0 and p["corners"] == 8, p
assert len(p["patch_area"]) == 6 and all(a > 0 for a in p["patch_area"]) and p["method"], p
print("report ok:", r["vertices"], "vertices,", r["inverted_tetrahedra"], "inverted tets")
PY
