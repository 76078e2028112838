#!/usr/bin/env bash
# The CLI's progress line: nothing on stderr when it is not a terminal (logs stay clean);
# one line per stage, ending at 100%, when it is (a pseudo-terminal made by `script`).
set -u
cli="$1"
surface="$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failed=0

"$cli" parameterize --input "$surface" --output "$out/plain" --target-vertices 1500 \
  >"$out/stdout.txt" 2>"$out/stderr.txt" || { echo "parameterize failed:"; cat "$out/stderr.txt"; exit 1; }
if grep -q "%" "$out/stderr.txt" || grep -q $'\r' "$out/stderr.txt" "$out/stdout.txt"; then
  echo "progress text in a non-terminal run:"; cat -A "$out/stderr.txt" | head; failed=1
fi
echo "non-terminal stderr: $(wc -c <"$out/stderr.txt") bytes (warnings only)"

if ! command -v script >/dev/null; then
  echo "no 'script' command: terminal case not tested"
  exit $failed
fi
# script -q -e -c runs the command on a pseudo-terminal and copies what it writes.
script -q -e -c "'$cli' parameterize --input '$surface' --output '$out/tty' --target-vertices 1500" \
  /dev/null </dev/null >"$out/tty.txt" 2>&1 || { echo "parameterize on a terminal failed:"; cat "$out/tty.txt"; exit 1; }
# The finished lines: what the terminal shows once each \r has overwritten the line.
tr '\r' '\n' <"$out/tty.txt" | sed 's/\x1b\[K//g' >"$out/tty_lines.txt"
for stage in tetrahedralize partition "harmonic forms" "cuboid map"; do
  if ! grep -q "harmonic-transfer: $stage *100%" "$out/tty_lines.txt"; then
    echo "no finished progress line for '$stage'"; failed=1
  fi
  steps=$(grep -c "harmonic-transfer: $stage " "$out/tty_lines.txt")
  echo "$stage: $steps progress updates"
  [ "$steps" -ge 2 ] || { echo "'$stage' has fewer than 2 progress updates"; failed=1; }
done
# One line per stage: the newlines of the stages (the rewrites use \r only).
lines=$(grep -c "harmonic-transfer: .*100%" <(sed 's/\x1b\[K//g' "$out/tty.txt" | tr -d '\r'))
echo "terminal output lines with 100%: $lines"
grep -q "parameterized" "$out/tty.txt" || { echo "no summary line on the terminal"; failed=1; }
[ $failed = 0 ] && echo "progress line ok"
exit $failed
