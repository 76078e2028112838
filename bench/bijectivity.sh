#!/usr/bin/env bash
# The bijectivity repair on the real meshes: inverted tets before and after, vertices
# outside the cuboid, folded boundary triangles, flips, repair seconds, from report.json of
# `harmonic-transfer parameterize`, at default size and at 15k / 40k / 90k target
# vertices; fandisk also with --frame search. The default frame is auto: where the principal
# frame's repaired map still folds, the frame search runs (the "frame" column says
# "auto: search" then, and "principal after" is the principal frame's count). Prints a
# markdown table (BENCHMARKS.md, "Bijectivity repair").
#   bash bench/bijectivity.sh [OUTDIR [--table]]   (--table: only the table, from OUTDIR)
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
table() { # one row per run from its report.json
  /usr/bin/python3 - "$out" "${runs[@]}" <<'PY'
import json, os, sys
out, runs = sys.argv[1], sys.argv[2:]
print("| mesh | target | frame | vertices | tets | inverted before | after | principal after | outside before | after"
      " | folded boundary before | after | mean MIPS before | after | max MIPS before | after | flips | repair s | total s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for run in runs:
    mesh, size, *frame = run.split()
    name = f"{mesh}-{size}" + (f"-{frame[0]}" if frame else "")
    path = os.path.join(out, name, "report.json")
    if not os.path.exists(path):
        print(f"| {mesh} | {size} | {frame[0] if frame else 'auto'} | failed |")
        continue
    r = json.load(open(path))
    fb = r.get("frame_fallback", {})
    label = frame[0] if frame else ("auto: search" if fb.get("used") else "auto")
    principal = fb["principal_inverted"] if fb.get("tried") else (r["inverted_tetrahedra"] if not frame else "-")
    print("| %s | %s | %s | %d | %d | %d | %d | %s | %d | %d | %d | %d | %.3g | %.3g | %.3g | %.3g | %s | %.2f | %.1f |" % (
        mesh, size, label, r["vertices"], r["tetrahedra"],
        r["inverted_before_repair"], r["inverted_tetrahedra"], principal, r["outside_cuboid_before_repair"],
        r["outside_cuboid"], r["folded_boundary_before_repair"], r["folded_boundary_after_repair"],
        r["mips_mean_before_repair"], r["mips_mean"], r["mips_max_before_repair"], r["mips_max"],
        r.get("repair_flips", "-"), r["timings_s"].get("repair", 0), r["timings_s"].get("total", 0)))
PY
}
if [ "${2:-}" = "--table" ]; then table; exit 0; fi
for run in "${runs[@]}"; do
  read -r mesh size frame <<< "$run"
  dir="$out/$mesh-$size${frame:+-$frame}"
  args=(--input "$data/$mesh.obj" --output "$dir")
  [ "$size" != default ] && args+=(--target-vertices "$size")
  [ -n "${frame:-}" ] && args+=(--frame "$frame")
  "$cli" parameterize "${args[@]}" > /dev/null 2> "$dir.log" || echo "bench: $run failed: $(tail -1 "$dir.log")" >&2
done
table
