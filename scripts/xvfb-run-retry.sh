#!/usr/bin/env bash
# Runs a program under its own Xvfb, tried up to three times.
#
# xvfb-run -a picks "the first free display" by looking for lock files and then starts the
# server: two tests started together under ctest -j 2 can pick the same number, and one of
# them dies with "bad X server connection". Here the server picks its own display
# (-displayfd: it binds the socket first and then writes the number), so two servers can
# never share one. The retry is kept for a server that does not come up on a loaded machine;
# a program that fails for its own reasons fails all three times.
set -u

run_once() {
  local dir status display="" xpid ppid_
  dir=$(mktemp -d "${TMPDIR:-/tmp}/ht-xvfb.XXXXXX") || return 1
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset \
    3>"$dir/display" >"$dir/log" 2>&1 &
  xpid=$!
  for _ in $(seq 1 300); do            # up to 30 s for the server to be ready
    display=$(tr -dc '0-9' <"$dir/display")
    [ -n "$display" ] && break
    kill -0 "$xpid" 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "$display" ]; then
    echo "xvfb-run-retry: Xvfb did not start:" >&2
    cat "$dir/log" >&2
    kill "$xpid" 2>/dev/null; wait "$xpid" 2>/dev/null
    rm -rf "$dir"
    return 125
  fi
  # In the background, so that a signal (timeout's TERM) reaches the trap at once and
  # neither the program nor its server is left behind.
  DISPLAY=":$display" "$@" <&0 &
  ppid_=$!
  trap 'kill "$ppid_" "$xpid" 2>/dev/null; rm -rf "$dir"; exit 143' TERM INT HUP
  wait "$ppid_"
  status=$?
  trap - TERM INT HUP
  kill "$xpid" 2>/dev/null; wait "$xpid" 2>/dev/null
  rm -rf "$dir"
  return "$status"
}

status=1
for attempt in 1 2 3; do
  run_once "$@" && exit 0
  status=$?
  echo "xvfb-run-retry: attempt $attempt failed with status $status" >&2
  sleep 2
done
exit "$status"
