#!/usr/bin/env bash
# --optimize-time-limit: a limit already spent stops the optimization before its first
# Newton step; the run still succeeds, report.json says optimization_timed_out and its
# `bijective` is what the map it wrote is (checked against the counts it reports; blob's
# harmonic map has inverted tets, so it is false here). A negative limit is refused. (That
# a limit never reached changes nothing, to the bit, is TestMapOptimization's.)
set -u
cli="$1" surface="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
if "$cli" parameterize --input "$surface" --output "$work/negative" --optimize-time-limit -1 >/dev/null 2>"$work/stderr"; then
  echo "FAIL a negative limit was taken"; failures=$((failures + 1))
elif ! grep -q -- "--optimize-time-limit must be at least 0" "$work/stderr"; then
  echo "FAIL negative limit message:"; cat "$work/stderr"; failures=$((failures + 1))
else echo "ok   negative limit refused: $(cat "$work/stderr")"; fi
if ! "$cli" parameterize --input "$surface" --output "$work/limited" --target-vertices 3000 \
  --optimize-time-limit 0.000001 >/dev/null 2>"$work/limited.stderr"; then
  echo "FAIL limited run:"; cat "$work/limited.stderr"; failures=$((failures + 1))
fi
/usr/bin/python3 - "$work" <<'PY' || failures=$((failures + 1))
import json, sys
work = sys.argv[1]
limited = json.load(open(f"{work}/limited/report.json"))
failures = []
if limited["optimization_timed_out"] is not True:
    failures.append("the spent limit did not time out")
if limited["optimization_iterations"] != 0:
    failures.append(f"{limited['optimization_iterations']} Newton steps after the limit")
r = limited
truth = r["inverted_tetrahedra"] == 0 and r["numerically_flat"] == 0 and r["outside_cuboid"] == 0
if r["bijective"] != truth:
    failures.append(f"bijective {r['bijective']} but {r['inverted_tetrahedra']} inverted, "
                    f"{r['numerically_flat']} flat, {r['outside_cuboid']} outside")
if r["inverted_tetrahedra"] == 0:
    failures.append("blob's harmonic map was expected to have inverted tets (the test needs them)")
print("\n".join("FAIL " + f for f in failures) or
      f"ok   timed out after 0 steps: bijective {r['bijective']}, {r['inverted_tetrahedra']} inverted")
sys.exit(1 if failures else 0)
PY
if ! grep -q "stopped at its time limit" "$work/limited.stderr"; then
  echo "FAIL no warning of the time limit:"; cat "$work/limited.stderr"; failures=$((failures + 1))
else echo "ok   warning: $(grep "time limit" "$work/limited.stderr" | head -n 1)"; fi
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
