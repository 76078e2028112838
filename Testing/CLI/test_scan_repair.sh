#!/usr/bin/env bash
# A self-intersecting "real scan" (bunny with a bump pushed through a thin wall, made at
# test time: derived from the shared data, never committed). Without the option the CLI
# fails naming the count; with --repair-self-intersections it reports pairs found, 0 left
# and the Hausdorff distance, and writes a sound parameterization.
set -u
cli="$1"
data="$2"
if [ ! -f "$data/bunny.obj" ]; then
  echo "skipped: the shared data folder is absent ($data)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
/usr/bin/python3 "$here/../BadInput/make_scan_with_self_intersections.py" "$data/bunny.obj" "$work/scan.obj" ||
  { echo "FAIL: could not make the scan"; exit 1; }

if "$cli" parameterize --input "$work/scan.obj" --output "$work/refused" 2>"$work/stderr" >/dev/null; then
  echo "FAIL: the self-intersecting scan was accepted without the repair option"; exit 1
fi
[ "$(grep -c . "$work/stderr")" -eq 1 ] || { echo "FAIL: not one line:"; cat "$work/stderr"; exit 1; }
grep -Eq "intersects itself: [0-9]+ pairs" "$work/stderr" || { echo "FAIL: no count:"; cat "$work/stderr"; exit 1; }
[ ! -e "$work/refused" ] || [ -z "$(ls -A "$work/refused")" ] || { echo "FAIL: files written on failure"; exit 1; }
echo "ok   without the option: $(cat "$work/stderr")"

# The harmonic map: this test is about the surface's repair (the map's optimization has its
# own tests, and took most of this one's time under the sanitizers).
"$cli" parameterize --input "$work/scan.obj" --output "$work/repaired" --repair-self-intersections \
  --map harmonic 2>"$work/stderr" >"$work/stdout" || { echo "FAIL: the repair run failed:"; cat "$work/stderr"; exit 1; }
grep -Eq "repaired [0-9]+ self-intersecting triangle pairs \(0 left, Hausdorff distance" "$work/stderr" ||
  { echo "FAIL: no repair line:"; cat "$work/stderr"; exit 1; }
echo "ok   with the option: $(grep repaired "$work/stderr")"
/usr/bin/python3 - "$work/repaired/report.json" "$work/scan.obj" <<'PY' || exit 1
import json, sys
r = json.load(open(sys.argv[1]))
points = [list(map(float, l.split()[1:4])) for l in open(sys.argv[2]) if l.startswith("v ")]
diagonal = sum((max(p[k] for p in points) - min(p[k] for p in points)) ** 2 for k in range(3)) ** 0.5
found, left, hausdorff = r["self_intersections_found"], r["self_intersections_left"], r["repair_hausdorff_distance"]
assert 10 <= found <= 200, f"a few dozen pairs expected, {found} found"
assert left == 0, left
assert 0 < hausdorff < 0.05 * diagonal, (hausdorff, diagonal)
counts = r["patch_triangle_counts"]
assert len(counts) == 6 and all(c > 0 for c in counts) and sum(counts) == r["boundary_triangles"], counts
assert r["layout_corners"] == 8, r["layout_corners"]
for k in ("u_range", "v_range", "w_range"):
    lo, hi = r[k]
    assert -1e-2 < lo <= 1e-9 and 1 - 1e-9 <= hi < 1 + 1e-2, (k, lo, hi)
assert r["vertices"] > 3000 and r["tetrahedra"] > 3 * r["vertices"], (r["vertices"], r["tetrahedra"])
print(f"ok   report: {found} pairs found, {left} left, Hausdorff {hausdorff:.4g} ({hausdorff / diagonal:.2%} of the "
      f"diagonal), {r['vertices']} vertices, {r['tetrahedra']} tets, patches {counts}, 8 corners, "
      f"{r['inverted_tetrahedra']} inverted tets")
PY
