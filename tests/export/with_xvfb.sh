#!/bin/sh
# Runs a command under a private virtual X display: Debian's ParaView (pvpython) renders through
# X. Xvfb picks a free display number itself (-displayfd), so parallel runs do not collide, and
# is stopped when the command ends (-noreset: it does not restart between two connections of the
# command, which a reconnecting client could hit); the command's exit status is returned.
# Usage: tests/export/with_xvfb.sh pvpython tests/export/read_xdmf.py FILE.xdmf K OUT.png
set -eu
dir=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1920x1200x24 -nolisten tcp -noreset 3>"$dir/display" 2>"$dir/xvfb.log" &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true; rm -rf "$dir"' EXIT
tries=0
while [ ! -s "$dir/display" ]; do
  if ! kill -0 "$xvfb" 2>/dev/null || [ "$tries" -gt 600 ]; then
    echo "with_xvfb.sh: Xvfb did not start: $(cat "$dir/xvfb.log")" >&2
    exit 1
  fi
  tries=$((tries + 1))
  sleep 0.1
done
DISPLAY=":$(head -n 1 "$dir/display")" "$@"
