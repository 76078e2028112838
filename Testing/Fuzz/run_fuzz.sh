#!/usr/bin/env bash
# Runs the libFuzzer target on the seed corpus, one job, from a fixed seed:
#   run_fuzz.sh FUZZER SEED_DIR WORK_DIR
#     HT_FUZZ_RUNS=N: N inputs exactly (what CI runs: the same inputs every time, so a
#       CI failure is reproducible and not luck); otherwise HT_FUZZ_SECONDS (default 60)
#       bounds the time. HT_FUZZ_SEED (default 1) seeds the mutations; a random seed
#       (HT_FUZZ_SEED=0) is for exploring by hand.
#   run_fuzz.sh --skip                       (a build without the fuzzer: exit 77)
# New inputs go to WORK_DIR/corpus, never into the seed folder; a crash leaves its input
# in WORK_DIR/artifacts and fails the test (add it to the seed corpus once fixed).
set -u
if [ "${1:-}" = --skip ]; then
  echo "fuzz.prepare_surface skipped: this build has no fuzzer; configure with clang and libFuzzer:"
  echo "  cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DHT_BUILD_FUZZERS=ON -DHT_SANITIZE=address,undefined"
  echo "(scripts/test.sh's sanitizer build does this when clang is installed)"
  exit 77
fi
fuzzer="$1" seeds="$2" work="$3"
seconds="${HT_FUZZ_SECONDS:-60}"
seed="${HT_FUZZ_SEED:-1}"
if [ -n "${HT_FUZZ_RUNS:-}" ]; then bound=(-runs="$HT_FUZZ_RUNS"); what="$HT_FUZZ_RUNS inputs"
else bound=(-max_total_time="$seconds"); what="${seconds} s"; fi
rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# -timeout: one input may take 20 s (a hang is a finding); -max_len: OBJ texts up to 16 kB;
# -rss_limit_mb: 2 GB (a memory blow-up is a finding).
"$fuzzer" "${bound[@]}" -seed="$seed" -jobs=1 -workers=1 -timeout=20 -max_len=16384 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
  "$work/corpus" "$seeds" >"$work/log" 2>&1
status=$?
grep -E "^#[0-9]+ +(INITED|DONE)|stat::number_of_executed_units|stat::peak_rss_mb|new_units_added" "$work/log"
# slow-unit-* files (an input over 10 s, often just a loaded machine) are listed, not failed:
# a real hang exceeds -timeout and leaves a timeout-* file.
findings=$(ls "$work/artifacts" | grep -E '^(crash|leak|timeout|oom)-' || true)
slow=$(ls "$work/artifacts" | grep -E '^slow-unit-' || true)
[ -z "$slow" ] || echo "fuzz.prepare_surface: slow inputs (over 10 s here; rerun them alone): $slow"
if [ $status -ne 0 ] || [ -n "$findings" ]; then
  tail -n 60 "$work/log"
  echo "fuzz.prepare_surface: the fuzzer found a problem (exit $status); inputs in $work/artifacts:"
  ls -l "$work/artifacts"
  exit 1
fi
echo "fuzz.prepare_surface: $what (seed $seed), nothing found"
