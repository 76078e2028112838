#!/usr/bin/env bash
# The bijectivity repair on the real meshes: inverted tets before and after, vertices
# outside the cuboid, folded boundary triangles, flips, repair seconds, from report.json of
# `harmonic-transfer parameterize`, at default size and at 15k / 40k / 90k target
# vertices; fandisk also with --frame search. Prints a markdown table (BENCHMARKS.md,
# "Bijectivity repair").
#   bash bench/bijectivity.sh [OUTDIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/bin/harmonic-transfer"
data="$root/../shared/data"
out="${1:-$root/bench/results/bijectivity}"
mkdir -p "$out"
[ -d "$data" ] || { echo "bench: $data is absent"; exit 1; }
runs=(
  "spot default" "mannequin default" "bunny default" "max-planck default" "armadillo default"
  "fandisk default" "fandisk default search"
  "spot 15000" "bunny 15000" "max-planck 15000" "fandisk 15000 search"
  "spot 40000" "bunny 40000" "max-planck 40000" "mannequin 40000" "fandisk 40000 search"
  "spot 90000" "bunny 90000" "mannequin 90000" "max-planck 90000"
)
echo "| mesh | target | frame | vertices | tets | inverted before | after | outside before | after | folded boundary before | after | flips | repair s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for run in "${runs[@]}"; do
  read -r mesh size frame <<< "$run"
  dir="$out/$mesh-$size${frame:+-$frame}"
  args=(--input "$data/$mesh.obj" --output "$dir")
  [ "$size" != default ] && args+=(--target-vertices "$size")
  [ -n "${frame:-}" ] && args+=(--frame "$frame")
  "$cli" parameterize "${args[@]}" > /dev/null 2> "$dir.log" || { echo "| $mesh | $size | ${frame:-principal} | failed: $(tail -1 "$dir.log") |"; continue; }
  /usr/bin/python3 - "$dir/report.json" "$mesh" "$size" "${frame:-principal}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("| %s | %s | %s | %d | %d | %d | %d | %d | %d | %d | %d | %s | %.2f |" % (
    sys.argv[2], sys.argv[3], sys.argv[4], r["vertices"], r["tetrahedra"],
    r["inverted_before_repair"], r["inverted_tetrahedra"], r["outside_cuboid_before_repair"],
    r["outside_cuboid"], r["folded_boundary_before_repair"], r["folded_boundary_after_repair"],
    r.get("repair_flips", "-"), r["timings_s"].get("repair", 0)))
PY
done
