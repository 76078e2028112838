#!/usr/bin/env bash
# The layout is the one given: parameterize's default frame is the principal axes, the map
# is made one to one and optimized in that frame (--map optimized, the default), and no
# frame is ever searched behind the user's back (--frame search is an explicit choice;
# --frame auto is refused). The report gives the map's distortion next to the harmonic
# map's (--map harmonic keeps the paper's map). Part blob: the bundled blob; part bunny:
# ../shared/data/bunny.obj, whose harmonic map folds and squeezes.
set -eu
cli="$1"
blob="$2"
data="$3"
part="$4"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [ "$part" = blob ]; then
  if "$cli" parameterize --input "$blob" --output "$out/auto" --frame auto 2>"$out/auto.log"; then
    echo "FAIL: --frame auto was accepted"; exit 1
  fi
  grep -q "frame search" "$out/auto.log" || { cat "$out/auto.log"; echo "FAIL: no explanation"; exit 1; }
  [ ! -e "$out/auto/report.json" ] || { echo "FAIL: a refused run wrote a report"; exit 1; }
  "$cli" parameterize --input "$blob" --output "$out/blob" >/dev/null
  "$cli" parameterize --input "$blob" --output "$out/harmonic" --map harmonic >/dev/null
  /usr/bin/python3 - "$out/blob/report.json" "$out/harmonic/report.json" <<'PY'
import json, sys
r, h = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert r["map"] == "optimized" and h["map"] == "harmonic", (r["map"], h["map"])
assert r["bijective"] and r["inverted_tetrahedra"] == 0 and r["numerically_flat"] == 0, r
assert "frame_search" not in r["partition"] and "frame_fallback" not in r, r["partition"]
assert r["partition"]["frame"] == h["partition"]["frame"], "the optimization changed the frame"
d, dh = r["distortion"], r["distortion_harmonic"]
assert d["mips_p99"] <= dh["mips_p99"] * 1.0001, (d, dh)
assert d["volume_ratio_min"] >= dh["volume_ratio_min"], (d, dh)
assert h["distortion"] == h["distortion_harmonic"], "--map harmonic must report the map it wrote"
print(f"ok   blob: p99 MIPS {dh['mips_p99']:.3g} -> {d['mips_p99']:.3g}, "
      f"min volume ratio {dh['volume_ratio_min']:.3g} -> {d['volume_ratio_min']:.3g}")
PY
  exit 0
fi
if [ ! -f "$data/bunny.obj" ]; then
  echo "skipped: the shared data folder is absent ($data)"
  exit 77
fi
"$cli" parameterize --input "$data/bunny.obj" --output "$out/bunny" >/dev/null 2>"$out/bunny.log"
/usr/bin/python3 - "$out/bunny/report.json" "$out/bunny.log" <<'PY'
import json, sys
r, log = json.load(open(sys.argv[1])), open(sys.argv[2]).read()
assert r["inverted_before_repair"] > 0, "bunny's harmonic map folds: nothing to test otherwise"
assert r["inverted_tetrahedra"] == 0 and r["flat_tetrahedra"] == 0 and r["numerically_flat"] == 0, r
assert r["outside_cuboid"] == 0 and r["bijective"], r
assert "not one to one" not in log, log
d, dh = r["distortion"], r["distortion_harmonic"]
assert dh["numerically_flat"] > 0, "the harmonic map squeezes bunny's ears flat"
assert d["volume_ratio_min"] >= 1e-3, d
assert d["mips_p99"] <= 10 and d["mips_p99"] <= dh["mips_p99"], (d, dh)
print(f"ok   bunny: inverted {r['inverted_before_repair']} -> 0, flat {dh['numerically_flat']} -> 0, "
      f"p99 MIPS {dh['mips_p99']:.3g} -> {d['mips_p99']:.3g}, min volume ratio "
      f"{dh['volume_ratio_min']:.3g} -> {d['volume_ratio_min']:.3g}")
PY
