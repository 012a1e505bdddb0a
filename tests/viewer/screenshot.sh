#!/usr/bin/env bash
# screenshot.sh OUT.png XWD2PNG PROGRAM ARG...: with DISPLAY set (with_xvfb.sh),
# starts PROGRAM (rtview with --save-when-done, or gaigen-ui with --generate),
# waits for it to print its X window's id ('NAME: window 0x...'), dumps that
# window with xwd, converts it to OUT.png with XWD2PNG --not-blank (which fails
# on a blank image), and stops the program. Used by the tests and by
# scripts/screenshots.sh.
set -u
out=$1 xwd2png=$2
shift 2
if ! command -v xwd > /dev/null 2>&1; then
  echo "screenshot.sh: xwd is not installed (./deps.sh installs x11-apps)" >&2
  exit 1
fi
log=$(mktemp)
"$@" > "$log" 2>&1 &
pid=$!
stop() { kill "$pid" 2> /dev/null; wait "$pid" 2> /dev/null; rm -f "$log"; }
trap stop EXIT
id=""
for _ in $(seq 1 1200); do  # up to 60 s
  id=$(sed -n 's/^.*: window \(0x[0-9a-f]*\)$/\1/p' "$log" | head -n1)
  [ -n "$id" ] && break
  if ! kill -0 "$pid" 2> /dev/null; then
    echo "screenshot.sh: $1 exited before showing its window:" >&2
    cat "$log" >&2
    exit 1
  fi
  sleep 0.05
done
if [ -z "$id" ]; then
  echo "screenshot.sh: $1 printed no window id within 60 s:" >&2
  cat "$log" >&2
  exit 1
fi
sleep 0.3  # the last redraw
cat "$log"
xwd -silent -id "$id" -out "$out.xwd" || exit 1
"$xwd2png" "$out.xwd" "$out" --not-blank
rc=$?
rm -f "$out.xwd"
exit $rc
