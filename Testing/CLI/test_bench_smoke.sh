#!/usr/bin/env bash
# A smoke run of the benchmark driver on a tiny mesh: it runs and writes complete JSON.
# (Speed is measured by bench/run.sh, never in a test.)
set -eu
cli="$1"
mesh="$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$cli" bench --input "$mesh" --target-vertices 3000 --repeat 1 --output "$out/bench.json"
/usr/bin/python3 - "$out/bench.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for key in ("vertices", "tetrahedra", "peak_rss_mb", "solver", "seconds"):
    assert key in r, key
for stage in ("tetgen", "partition", "partition_labelling", "partition_flat_split", "solve_u", "solve_v", "solve_w", "scale", "integrate", "harmonic_total"):
    assert stage in r["seconds"] and r["seconds"][stage]["min"] >= 0, stage
assert r["vertices"] > 1000 and r["peak_rss_mb"] > 0
assert 0 < r["seconds"]["partition_labelling"]["min"] <= r["seconds"]["partition"]["min"] + 1e-3
print("bench smoke ok:", r["vertices"], "vertices, partition", r["seconds"]["partition"]["min"], "s, tetgen",
      r["seconds"]["tetgen"]["min"], "s")
PY
