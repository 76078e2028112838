#!/usr/bin/env bash
# --short-edge-fraction: a sphere with three vertices pulled next to a neighbour (to 1e-4
# of their edge, as marching cubes leaves them by a grid point) gets those three edges
# collapsed by default, with a warning and short_edges_collapsed in report.json; 0 keeps
# them; a fraction outside [0, 0.5] is refused.
set -u
cli="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
/usr/bin/python3 - "$work/pulled.obj" <<'PY'
import math, sys
t = (1 + math.sqrt(5)) / 2
v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
     (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
     (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
     (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
unit = lambda p: tuple(c / math.sqrt(sum(x * x for x in p)) for c in p)
v = [unit(p) for p in v]
for _ in range(3):
    mid, g = {}, []
    def m(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            v.append(unit(tuple((x + y) / 2 for x, y in zip(v[a], v[b]))))
            mid[key] = len(v) - 1
        return mid[key]
    for a, b, c in f:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    f = g
used = set()
for a, b, _ in f[::97]:
    if a in used or b in used or len(used) >= 6:
        continue
    used |= {a, b}
    v[a] = tuple(y + 1e-4 * (x - y) for x, y in zip(v[a], v[b]))
with open(sys.argv[1], "w") as out:
    out.writelines("v %.17g %.17g %.17g\n" % p for p in v)
    out.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f)
PY
for run in default:"" kept:"--short-edge-fraction 0"; do
  name=${run%%:*}; extra=${run#*:}
  # shellcheck disable=SC2086
  if ! "$cli" parameterize --input "$work/pulled.obj" --output "$work/$name" --map harmonic $extra \
    >/dev/null 2>"$work/$name.stderr"; then
    echo "FAIL $name run:"; cat "$work/$name.stderr"; failures=$((failures + 1))
  fi
done
/usr/bin/python3 - "$work" <<'PY' || failures=$((failures + 1))
import json, sys
work = sys.argv[1]
failures = []
default = json.load(open(f"{work}/default/report.json"))
kept = json.load(open(f"{work}/kept/report.json"))
if default["short_edges_collapsed"] != 3:
    failures.append(f"default: {default['short_edges_collapsed']} collapsed, 3 expected")
if kept["short_edges_collapsed"] != 0:
    failures.append(f"--short-edge-fraction 0: {kept['short_edges_collapsed']} collapsed")
if default["boundary_triangles"] != kept["boundary_triangles"] - 6:
    failures.append(f"boundary triangles {default['boundary_triangles']} against {kept['boundary_triangles']}")
print("\n".join("FAIL " + f for f in failures) or
      f"ok   3 collapsed by default ({default['boundary_triangles']} boundary triangles), none with 0")
sys.exit(1 if failures else 0)
PY
if ! grep -q "3 edges shorter than 1% of the mean edge length collapsed" "$work/default.stderr"; then
  echo "FAIL no warning of the collapse:"; cat "$work/default.stderr"; failures=$((failures + 1))
else echo "ok   warning: $(grep collapsed "$work/default.stderr")"; fi
if "$cli" parameterize --input "$work/pulled.obj" --output "$work/wide" --short-edge-fraction 0.6 \
  >/dev/null 2>"$work/wide.stderr"; then
  echo "FAIL a fraction of 0.6 was taken"; failures=$((failures + 1))
elif ! grep -q -- "--short-edge-fraction must be between 0 and 0.5" "$work/wide.stderr"; then
  echo "FAIL fraction message:"; cat "$work/wide.stderr"; failures=$((failures + 1))
else echo "ok   0.6 refused"; fi
[ -e "$work/wide" ] && { echo "FAIL the refused run left $work/wide"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
