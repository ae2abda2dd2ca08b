#!/bin/sh
# with_xvfb.sh COMMAND [ARGUMENTS...]: run COMMAND on a private virtual X
# server (Xvfb, 1280 x 1024, 24-bit colour) and exit with COMMAND's status.
#
# The tests of `view` use this instead of xvfb-run: the server picks a free
# display itself and tells its number through a file descriptor
# (-displayfd), so tests running in parallel cannot race for one, and there
# is no authority file (local clients may connect to a server started
# without -auth). xvfb-run's clean-up at exit sometimes failed after the
# command had succeeded and replaced its status by 5.
# Exit status 125: Xvfb could not be started.
set -u
dir=$(mktemp -d "${TMPDIR:-/tmp}/with_xvfb.XXXXXX") || exit 125
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" 2>"$dir/server.log" &
server=$!
# Wait (at most 30 s) for the server to write its display number.
tries=0
while [ ! -s "$dir/display" ]; do
  if ! kill -0 "$server" 2>/dev/null || [ "$tries" -ge 300 ]; then
    echo "with_xvfb.sh: Xvfb did not start: $(grep -v '^(EE) *$' "$dir/server.log" | tail -n 1)" >&2
    kill "$server" 2>/dev/null
    rm -rf "$dir"
    exit 125
  fi
  sleep 0.1
  tries=$((tries + 1))
done
display=$(head -n 1 "$dir/display")
DISPLAY=":$display" "$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
rm -rf "$dir"
exit "$status"
