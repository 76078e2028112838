#!/usr/bin/env bash
# The map optimization on the real meshes, in the principal frame (the default; no frame
# search): inverted and numerically flat tets, vertices outside the cuboid, p99 MIPS and
# least volume ratio of the harmonic map and of the optimized one, flips, seconds, from
# report.json of `harmonic-transfer parameterize`, at default size and at 15k / 40k / 90k
# target vertices; fandisk also with --frame search. Prints a markdown table
# (BENCHMARKS.md, "Map optimization").
#   bash bench/bijectivity.sh [OUTDIR [--table]]   (--table: only the table, from OUTDIR)
# Each run is also checked by ../shared/measure/check_distortion.py, check_inverted.py and
# check_hex.py (17^3 points) when that folder exists (their lines go to OUTDIR/measure.txt).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${BENCH_CLI:-$root/build/bin/harmonic-transfer}"  # BENCH_CLI: e.g. an installed copy
data="${BENCH_DATA:-$root/../shared/data}"  # BENCH_DATA: another folder of .obj surfaces
out="${1:-$root/bench/results/bijectivity}"
mkdir -p "$out"
[ -d "$data" ] || { echo "bench: $data is absent"; exit 1; }
runs=(
  "spot default" "mannequin default" "bunny default" "max-planck default" "armadillo default"
  "fandisk default" "fandisk default search"
  "spot 15000" "bunny 15000" "max-planck 15000" "fandisk 15000"
  "spot 40000" "bunny 40000" "max-planck 40000" "mannequin 40000" "fandisk 40000"
  "spot 90000" "bunny 90000" "mannequin 90000" "max-planck 90000"
)
# BENCH_RUNS="mesh size[ frame];..." runs only those (e.g. "bunny default;spot 15000").
if [ -n "${BENCH_RUNS:-}" ]; then IFS=';' read -r -a runs <<< "$BENCH_RUNS"; fi
table() { # one row per run from its report.json
  /usr/bin/python3 - "$out" "${runs[@]}" <<'PY'
import json, os, sys
out, runs = sys.argv[1], sys.argv[2:]
print("| mesh | target | frame | vertices | tets | inverted before | after | flat before | after | outside after"
      " | p99 MIPS before | after | min volume ratio before | after | flips | tetgen s | optimize s | total s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for run in runs:
    mesh, size, *frame = run.split()
    name = f"{mesh}-{size}" + (f"-{frame[0]}" if frame else "")
    path = os.path.join(out, name, "report.json")
    if not os.path.exists(path):
        print(f"| {mesh} | {size} | {frame[0] if frame else 'principal'} | failed |")
        continue
    r = json.load(open(path))
    d, h, t = r["distortion"], r["distortion_harmonic"], r["timings_s"]
    print("| %s | %s | %s | %d | %d | %d | %d | %d | %d | %d | %.3g | %.3g | %.2g | %.2g | %s | %.1f | %.1f | %.1f |" % (
        mesh, size, frame[0] if frame else "principal", r["vertices"], r["tetrahedra"],
        r["inverted_before_repair"], r["inverted_tetrahedra"], h["numerically_flat"], r["numerically_flat"],
        r["outside_cuboid"], h["mips_p99"], d["mips_p99"], h["volume_ratio_min"], d["volume_ratio_min"],
        r.get("repair_flips", "-"), t.get("tetrahedralize", 0), t.get("repair_optimize", 0), t.get("total", 0)))
PY
}
if [ "${2:-}" = "--table" ]; then table; exit 0; fi
for run in "${runs[@]}"; do
  read -r mesh size frame <<< "$run"
  dir="$out/$mesh-$size${frame:+-$frame}"
  args=(--input "$data/$mesh.obj" --output "$dir")
  [ "$size" != default ] && args+=(--target-vertices "$size")
  [ -n "${frame:-}" ] && args+=(--frame "$frame")
  # BENCH_ARGS: more options for every run (e.g. --repair-self-intersections)
  [ -n "${BENCH_ARGS:-}" ] && read -r -a extra <<< "$BENCH_ARGS" && args+=("${extra[@]}")
  "$cli" parameterize "${args[@]}" > /dev/null 2> "$dir.log" || echo "bench: $run failed: $(tail -1 "$dir.log")" >&2
  if [ -d "$root/../shared/measure" ] && [ -f "$dir/volume.vtu" ]; then
    echo "$run: $(/usr/bin/python3 "$root/../shared/measure/check_distortion.py" "$dir" || true);" \
      "$(/usr/bin/python3 "$root/../shared/measure/check_inverted.py" "$dir/volume.vtu" || true);" \
      "$(PYTHONPATH="$root/build/lib/python3/dist-packages" /usr/bin/python3 \
        "$root/../shared/measure/check_hex.py" "$dir/volume.vtu" 17 2>/dev/null | tail -n 1 || true)" >> "$out/measure.txt"
  fi
done
table
