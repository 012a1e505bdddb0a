#!/usr/bin/env bash
# with_xvfb.sh COMMAND [ARG...]: runs COMMAND in an X server of its own, an
# Xvfb on a display number it picks itself (-displayfd: the first free one),
# then stops that server. DISPLAY is set for the command; its exit status is
# this script's. Where no X server can start (no Xvfb: ./deps.sh installs it,
# or Xvfb fails), it prints why and exits 77, which ctest reports as skipped.
set -u
if ! command -v Xvfb > /dev/null 2>&1; then
  echo "SKIPPED: Xvfb is not installed (./deps.sh installs xvfb); these tests need an X server"
  exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/with_xvfb.XXXXXX")
xpid=""
cleanup() {
  if [ -n "$xpid" ]; then
    kill "$xpid" 2> /dev/null
    wait "$xpid" 2> /dev/null
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3> "$dir/display" 2> "$dir/xvfb.log" &
xpid=$!
for _ in $(seq 1 200); do  # up to 10 s
  [ -s "$dir/display" ] && break
  if ! kill -0 "$xpid" 2> /dev/null; then
    echo "SKIPPED: Xvfb could not start:"
    sed 's/^/  /' "$dir/xvfb.log"
    xpid=""
    exit 77
  fi
  sleep 0.05
done
if [ ! -s "$dir/display" ]; then
  echo "SKIPPED: Xvfb did not report a display within 10 s"
  exit 77
fi
export DISPLAY=":$(head -n1 "$dir/display")"
echo "with_xvfb.sh: Xvfb on $DISPLAY (pid $xpid)"
"$@"
rc=$?
exit $rc
