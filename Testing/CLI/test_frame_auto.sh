#!/usr/bin/env bash
# --frame auto, parameterize's default: the principal frame, and the frame search only where
# the repaired principal map still folds; the better map is kept and report.json says so
# (frame_fallback). On fandisk the principal frame folds after the repair (measured 559
# inverted tets) and the search's frame does not; on the bundled blob the principal frame
# is one to one and the search does not run. The last argument picks the part: blob or
# fandisk (the sanitizer run skips the fandisk part, which takes minutes there).
set -eu
cli="$1"
blob="$2"
data="$3"
part="$4"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [ "$part" = blob ]; then
"$cli" parameterize --input "$blob" --output "$out/blob" >/dev/null
/usr/bin/python3 - "$out/blob/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["bijective"] and r["inverted_tetrahedra"] == 0, r
assert not r["frame_fallback"]["tried"] and not r["frame_fallback"]["used"], r["frame_fallback"]
assert "frame_search" not in r["partition"], r["partition"]
print("ok   blob: one to one in the principal frame, no search")
PY
exit 0
fi
if [ ! -f "$data/fandisk.obj" ]; then
  echo "skipped: the shared data folder is absent ($data); the fallback itself is untested"
  exit 77
fi
"$cli" parameterize --input "$data/fandisk.obj" --output "$out/principal" --frame principal 2>"$out/principal.log" >/dev/null
"$cli" parameterize --input "$data/fandisk.obj" --output "$out/auto" 2>"$out/auto.log" >/dev/null
/usr/bin/python3 - "$out/principal/report.json" "$out/auto/report.json" "$out/principal.log" "$out/auto.log" <<'PY'
import json, sys
p, a = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
plog, alog = open(sys.argv[3]).read(), open(sys.argv[4]).read()
assert not p["frame_fallback"]["tried"], "--frame principal never falls back"
assert p["inverted_tetrahedra"] > 0, "fandisk's principal frame must fold for this test to test anything"
assert "Frame = Search" in plog, plog
f = a["frame_fallback"]
assert f["tried"] and f["used"], f
assert f["principal_inverted"] == p["inverted_tetrahedra"], (f, p["inverted_tetrahedra"])
assert f["seconds"] > 0, f
assert a["inverted_tetrahedra"] == 0 and a["outside_cuboid"] == 0 and a["bijective"], a
assert a["partition"]["frame_search"]["choice"] >= 0, a["partition"]
assert "inverted" not in alog, alog  # no warning left: the kept map is one to one
print(f"ok   fandisk: principal {p['inverted_tetrahedra']} inverted -> auto 0 "
      f"(search choice {a['partition']['frame_search']['choice']}, {f['seconds']:.1f} s)")
PY
