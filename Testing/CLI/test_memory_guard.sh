#!/usr/bin/env bash
# The memory guard: a size whose estimated peak exceeds the memory available is refused
# at once with both figures and nothing written; --ignore-memory-estimate is taken by the
# parser; an allocation that fails all the same ends with a message, not a kill.
set -u
cli="$1" surface="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

start=$(date +%s)
"$cli" parameterize --input "$surface" --output "$work/huge" --target-vertices 100000000 \
  >"$work/stdout" 2>"$work/stderr"
status=$? seconds=$(($(date +%s) - start))
if [ $status -eq 0 ]; then echo "FAIL refusal: exit 0"; failures=$((failures + 1))
elif [ "$(grep -c . "$work/stderr")" -ne 1 ]; then echo "FAIL refusal: not one line:"; cat "$work/stderr"; failures=$((failures + 1))
elif ! grep -q "not enough memory: a mesh of about 100000000 vertices needs about .* GB with the optimized map (measured; the harmonic map, --map harmonic or Enforce Bijectivity off, about .* GB) and .* GB are available" "$work/stderr" ||
  ! grep -q -- "--ignore-memory-estimate" "$work/stderr"; then
  echo "FAIL refusal: message:"; cat "$work/stderr"; failures=$((failures + 1))
elif [ -d "$work/huge" ] && [ -n "$(ls -A "$work/huge")" ]; then echo "FAIL refusal: files written"; failures=$((failures + 1))
elif [ "$seconds" -gt 20 ]; then echo "FAIL refusal: took $seconds s"; failures=$((failures + 1))
else echo "ok   refusal in ${seconds} s: $(cat "$work/stderr")"; fi

# The estimate is the map's: under a limit of 300 MB (HT_MEMORY_LIMIT), 20,000 vertices are
# refused for the optimized map (about 0.6 GB) before TetGen, and go through for the harmonic
# map (about 0.13 GB).
HT_MEMORY_LIMIT=3e8 "$cli" parameterize --input "$surface" --output "$work/limited" --target-vertices 20000 \
  >/dev/null 2>"$work/stderr"
status=$?
if [ $status -eq 0 ] || ! grep -q "not enough memory.*with the optimized map.*0.3 GB are available" "$work/stderr"; then
  echo "FAIL optimized map under 300 MB: exit $status"; cat "$work/stderr"; failures=$((failures + 1))
elif [ -d "$work/limited" ] && [ -n "$(ls -A "$work/limited")" ]; then echo "FAIL optimized map under 300 MB: files written"; failures=$((failures + 1))
else echo "ok   optimized map refused under 300 MB: $(cat "$work/stderr")"; fi
if HT_MEMORY_LIMIT=3e8 "$cli" parameterize --input "$surface" --output "$work/limited" --target-vertices 20000 \
  --map harmonic >/dev/null 2>"$work/stderr" && [ -f "$work/limited/report.json" ]; then
  echo "ok   harmonic map under 300 MB"
else echo "FAIL harmonic map under 300 MB:"; cat "$work/stderr"; failures=$((failures + 1)); fi

# The override is an option of parameterize and transfer (the parser names what is
# missing, not an unknown option), and a run with it goes through.
for command in parameterize transfer; do
  "$cli" $command --ignore-memory-estimate >/dev/null 2>"$work/stderr"
  if grep -q "unknown option" "$work/stderr" || ! grep -q "needs --" "$work/stderr"; then
    echo "FAIL $command --ignore-memory-estimate not taken:"; head -n 1 "$work/stderr"; failures=$((failures + 1))
  else echo "ok   $command takes --ignore-memory-estimate"; fi
done
if "$cli" parameterize --input "$surface" --output "$work/small" --ignore-memory-estimate --map harmonic >/dev/null 2>"$work/stderr" &&
  [ -f "$work/small/report.json" ]; then
  echo "ok   parameterize --ignore-memory-estimate on a small mesh"
else
  echo "FAIL parameterize --ignore-memory-estimate on a small mesh:"; cat "$work/stderr"; failures=$((failures + 1))
fi

# Out of memory for real: address space capped at 700 MB, the estimate ignored. Skipped
# where the program cannot start under the cap (AddressSanitizer reserves terabytes). The
# probe runs without the sanitizers' log files: its failure to start is expected there and
# is not a report of the program's.
if (ulimit -v 700000 && env -u ASAN_OPTIONS -u UBSAN_OPTIONS -u LSAN_OPTIONS "$cli" --help >/dev/null 2>&1); then
  (ulimit -v 700000 && exec "$cli" parameterize --input "$surface" --output "$work/oom" \
    --target-vertices 1000000 --map harmonic --ignore-memory-estimate) >/dev/null 2>"$work/stderr"
  status=$?
  if [ $status -eq 0 ] || [ $status -gt 128 ]; then echo "FAIL out of memory: exit $status"; cat "$work/stderr"; failures=$((failures + 1))
  elif ! grep -q "out of memory" "$work/stderr" || [ "$(grep -c . "$work/stderr")" -ne 1 ]; then
    echo "FAIL out of memory: message:"; cat "$work/stderr"; failures=$((failures + 1))
  elif [ -d "$work/oom" ] && [ -n "$(ls -A "$work/oom")" ]; then echo "FAIL out of memory: files written"; failures=$((failures + 1))
  else echo "ok   out of memory under a 700 MB cap: $(cat "$work/stderr")"; fi
else
  echo "skip out of memory: the program does not start under a 700 MB address-space cap here"
fi
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
