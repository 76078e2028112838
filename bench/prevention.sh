#!/usr/bin/env bash
# The prevention study of the bijectivity issue: how often does one TetGen quality option
# alone give a harmonic map without inverted tets on the real meshes? Each option, each
# mesh: `harmonic-transfer parameterize` with default partition and no repair; prints a
# markdown table of inverted tets and the fraction of negative cotangent weights.
#   bash bench/prevention.sh [mesh ...]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/bin/harmonic-transfer"
data="$root/../shared/data"
[ -d "$data" ] || { echo "prevention: $data is absent"; exit 1; }
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(bunny spot fandisk max-planck mannequin armadillo)
options=("" "--radius-edge 1.1" "--radius-edge 1.4" "--min-dihedral 10" "--min-dihedral 15")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| mesh | TetGen option | vertices | inverted tets | negative weights |"
echo "|---|---|---|---|---|"
for mesh in "${meshes[@]}"; do
  for option in "${options[@]}"; do
    # shellcheck disable=SC2086
    if timeout 600 "$cli" parameterize --input "$data/$mesh.obj" --output "$out/run" $option \
      --tetgen-time-limit 300 >"$out/log" 2>&1; then
      /usr/bin/python3 - "$out/run/report.json" "$mesh" "${option:-default (-q1.2)}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
neg = r["negative_cotangent_weights"] / max(r["edges"], 1)
print(f"| {sys.argv[2]} | {sys.argv[3]} | {r['vertices']:,} | {r['inverted_tetrahedra']:,} | {100 * neg:.1f}% |")
PY
    else
      echo "| $mesh | ${option:-default} | - | failed: $(tail -n 1 "$out/log") | - |"
    fi
  done
done
