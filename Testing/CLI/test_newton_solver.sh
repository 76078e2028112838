#!/usr/bin/env bash
# --newton-solver: the optimization's Newton systems preconditioned by a factorization
# (direct) or an AMG hierarchy (amg). Both make blob's map one to one; report.json counts
# what each did (amg: hierarchies set up, a factorization only for a system that not even
# a fresh hierarchy solved; direct: no hierarchy), and a value not known is refused. Where
# the build has no hypre, amg falls back to the factorization and says nothing else; the
# test then checks only the direct half and says so.
set -u
cli="$1" surface="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
if "$cli" parameterize --input "$surface" --output "$work/bad" --newton-solver lu >/dev/null 2>"$work/stderr"; then
  echo "FAIL --newton-solver lu was taken"; failures=$((failures + 1))
elif ! grep -q -- "--newton-solver must be 'automatic', 'direct' or 'amg'" "$work/stderr"; then
  echo "FAIL bad value message:"; cat "$work/stderr"; failures=$((failures + 1))
elif [ -e "$work/bad" ]; then
  echo "FAIL the refused run left $work/bad behind"; failures=$((failures + 1))
else echo "ok   bad value refused: $(cat "$work/stderr")"; fi
for solver in direct amg; do
  if ! "$cli" parameterize --input "$surface" --output "$work/$solver" --target-vertices 3000 \
    --newton-solver "$solver" >/dev/null 2>"$work/$solver.stderr"; then
    echo "FAIL $solver run:"; cat "$work/$solver.stderr"; failures=$((failures + 1))
  fi
done
/usr/bin/python3 - "$work" <<'PY' || failures=$((failures + 1))
import json, sys
work = sys.argv[1]
failures = []
direct = json.load(open(f"{work}/direct/report.json"))
amg = json.load(open(f"{work}/amg/report.json"))
for name, r in (("direct", direct), ("amg", amg)):
    if not (r["bijective"] is True and r["inverted_tetrahedra"] == 0 and r["numerically_flat"] == 0):
        failures.append(f"{name}: bijective {r['bijective']}, {r['inverted_tetrahedra']} inverted, "
                        f"{r['numerically_flat']} flat")
if direct["repair_amg_setups"] != 0 or direct["repair_factorizations"] == 0:
    failures.append(f"direct: {direct['repair_amg_setups']} AMG setups, {direct['repair_factorizations']} factorizations")
if amg["repair_amg_setups"] == 0:
    print("note amg: no hierarchy was set up (a build without hypre): only the direct half is checked")
elif amg["repair_factorizations"] != amg["repair_amg_unconverged"]:
    failures.append(f"amg: {amg['repair_factorizations']} factorizations for "
                    f"{amg['repair_amg_unconverged']} systems the hierarchy did not solve")
for name, r in (("direct", direct), ("amg", amg)):
    print(f"     {name}: p99 MIPS {r['distortion']['mips_p99']}, least volume ratio {r['distortion']['volume_ratio_min']}, "
          f"{r['repair_factorizations']} factorizations, {r['repair_amg_setups']} AMG setups")
print("\n".join("FAIL " + f for f in failures) or "ok   both solvers: one to one, counts as asked")
sys.exit(1 if failures else 0)
PY
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
