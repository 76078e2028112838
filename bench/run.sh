#!/usr/bin/env bash
# Runs the benchmark: the pipeline on the real meshes of ../shared/data at set sizes, each
# case in its own process (so peak memory is per case), then summarizes into
# bench/results/summary.md (pasted into BENCHMARKS.md).
#   bash bench/run.sh [quick]      quick: one small case, for CI smoke runs
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/bin/harmonic-transfer"
data="$root/../shared/data"
out="$root/bench/results"
mkdir -p "$out"
[ -d "$data" ] || { echo "bench: $data is absent"; exit 1; }

if [ "${1:-}" = "quick" ]; then
  "$cli" bench --input "$root/Data/blob.vtp" --target-vertices 5000 --repeat 1 --output "$out/quick.json"
  exit 0
fi

structure="$out/mannequin-inner.vtp" # 11,703 vertices: the transfer case of the issue
/usr/bin/python3 "$root/bench/make_structure.py" "$data/mannequin.obj" 0.35 "$structure"
repeat=3
for mesh in bunny spot mannequin; do
  for n in 15000 90000; do
    "$cli" bench --input "$data/$mesh.obj" --target-vertices $n --repeat $repeat --output "$out/$mesh-$n.json" ||
      echo "bench: $mesh at $n failed"
  done
done
"$cli" bench --input "$data/mannequin.obj" --target-vertices 90000 --repeat $repeat \
  --structure "$structure" --target "$data/spot.obj" --output "$out/transfer-mannequin-spot.json" ||
  echo "bench: transfer failed"
for n in 90000 300000 1000000; do
  "$cli" bench --input "$data/armadillo.obj" --target-vertices $n --repeat $([ $n -ge 1000000 ] && echo 1 || echo $repeat) \
    --output "$out/armadillo-$n.json" || echo "bench: armadillo at $n failed"
done
# The linear solvers on the same matrices: the pipeline's own armadillo mesh and partition.
"$cli" parameterize --input "$data/armadillo.obj" --output "$out/armadillo-volume" > /dev/null &&
  /usr/bin/python3 "$root/bench/export_volume.py" "$out/armadillo-volume/volume.vtu" "$out/armadillo.bin" &&
  for order in morton tetgen; do
    "$root/build/bin/solver_bench" - --volume "$out/armadillo.bin" --repeat 1 --order $order \
      --backends hypre,cholmod,eigen-ldlt,eigen-cg --reference cholmod --no-pipeline \
      > "$out/solvers-armadillo-$order.json" || echo "bench: solver comparison ($order) failed"
  done
/usr/bin/python3 "$root/bench/summarize.py" "$out" > "$out/summary.md"
cat "$out/summary.md"
