#!/usr/bin/env bash
# The map on shapes it was not tuned on: the real meshes turned by a random rotation, four
# of them bent, tapered and twisted, and three implicit shapes (bench/make_unseen_shapes.py),
# each parameterized with the defaults (principal frame, optimized map) by bench/bijectivity.sh,
# which checks every run with ../shared/measure too. Prints the markdown table of
# BENCHMARKS.md, "Unseen shapes".
#   bash bench/unseen.sh [OUTDIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/bench/results/unseen}"
mkdir -p "$out/shapes"
/usr/bin/python3 "$root/bench/make_unseen_shapes.py" "$out/shapes" > "$out/shapes.txt"
runs=""
# armadillo (95k vertices at the default size) last: it takes the longest.
while read -r name _; do runs+="$name default;"; done < <(grep -v armadillo "$out/shapes.txt"; grep armadillo "$out/shapes.txt" || true)
# A deformation can make a surface cross itself (max-planck bent by 90 degrees: 2 pairs of
# triangles): the repair option mends such crossings as it would a scan's, and does nothing
# to a clean surface.
BENCH_DATA="$out/shapes" BENCH_RUNS="${runs%;}" BENCH_ARGS="--repair-self-intersections" \
  bash "$root/bench/bijectivity.sh" "$out"
