#!/usr/bin/env bash
# The sanitizer run of scripts/test.sh (docs/decisions.md, "Sanitizers and fuzzing"):
# builds into build-asan with AddressSanitizer + UndefinedBehaviorSanitizer (no ParaView
# plugin or Python wrapping: the CLI and the filters only), runs every test but those on
# the real meshes (bunny, the smallest, stays for the partition and the scan repair; its
# parameterization and map-optimization tests, about 20 s each in Release, are left out
# with the others: they took minutes under the sanitizers), and fails on any
# sanitizer report, even one a test tolerated. With clang and
# libFuzzer it also builds the fuzzer and runs it on 3000 inputs from seed 1 (HT_FUZZ_RUNS).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
jobs="$(nproc 2>/dev/null || echo 2)"

config=(-DCMAKE_BUILD_TYPE=Release -DHT_SANITIZE=address,undefined -DHT_BUILD_PLUGIN=OFF)
fuzz_probe='extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }'
if command -v clang++ >/dev/null && echo "$fuzz_probe" |
  clang++ -x c++ -fsanitize=fuzzer,address,undefined - -o /dev/null 2>/dev/null; then
  config+=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-gline-tables-only
    -DHT_BUILD_FUZZERS=ON)
  echo "test-sanitizers: clang with libFuzzer"
else
  config+=(-DCMAKE_CXX_FLAGS=-g1)
  echo "test-sanitizers: no clang with libFuzzer; the default compiler, no fuzzer"
fi
start=$(date +%s)
cmake -S "$root" -B "$build" "${config[@]}" "$@" >"$root/build-asan.log" 2>&1 ||
  { tail -n 40 "$root/build-asan.log"; echo "test-sanitizers: configure failed (log: build-asan.log)"; exit 1; }
cmake --build "$build" -j "$jobs" >>"$root/build-asan.log" 2>&1 ||
  { grep -E "error|Error" "$root/build-asan.log" | head -n 40; echo "test-sanitizers: build failed (log: build-asan.log)"; exit 1; }
built=$(date +%s)
echo "test-sanitizers: built in $((built - start)) s"

# Reports go to files as well as failing the process: a script that expects a failure
# cannot hide one.
reports="$build/sanitizer-reports"
rm -rf "$reports" && mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:log_path=$reports/asan"
export LSAN_OPTIONS="suppressions=$root/Testing/Sanitizers/lsan.supp:fast_unwind_on_malloc=0:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan"
# The fuzz test runs a fixed set of inputs (seed 1, 3000 inputs, about a minute here): the
# same every time. HT_FUZZ_RUNS= (empty) and HT_FUZZ_SECONDS=N explore by time instead.
export HT_FUZZ_RUNS="${HT_FUZZ_RUNS-3000}"
export HT_FUZZ_SECONDS="${HT_FUZZ_SECONDS:-60}"
cd "$build"
status=0
# Left out as well: the CLI's end-to-end runs that repeat the parameterization the core and
# pipeline tests already run under the sanitizers (progress_line, bench_smoke, frame_given_*,
# parameterize_bunny and the pipeline's bunny took 2-6 minutes each here, about 18 minutes of
# the 31 of CI's run of 2026-12-20). They check formats and options, not memory. The hex
# mesh's and the correspondence's bunny tests parameterize bunny with the optimized map.
skip='armadillo|mannequin|[Ff]andisk|[Mm]ax.?[Pp]lanck|spot|Parameterizes/.bunny|parameterize_bunny|^Transfer[.]RealMesh|BijectivityRealMesh|bijectivity_repair|progress_line|bench_smoke|frame_given|HexMesh[.]Bunny|SharedMeshCopy'
ctest --output-on-failure -j 2 --timeout 900 -E "$skip" || status=$?
echo "test-sanitizers: tests ran in $(($(date +%s) - built)) s"
if [ -n "$(ls -A "$reports")" ]; then
  for report in "$reports"/*; do echo "== $report"; head -n 60 "$report"; done
  echo "test-sanitizers: sanitizer reports in $reports"
  exit 1
fi
exit "$status"
