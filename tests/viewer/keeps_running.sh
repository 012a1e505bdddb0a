#!/usr/bin/env bash
# keeps_running.sh PROGRAM ARG...: PROGRAM (under with_xvfb.sh) must still be
# running 3 seconds after it started (a bad scene gives a dialog, not an exit).
set -u
"$@" &
pid=$!
sleep 3
if kill -0 "$pid" 2> /dev/null; then
  kill "$pid"
  wait "$pid" 2> /dev/null
  echo "keeps_running.sh: $1 was still running after 3 s"
  exit 0
fi
wait "$pid"
echo "keeps_running.sh: $1 exited with status $? within 3 s" >&2
exit 1
