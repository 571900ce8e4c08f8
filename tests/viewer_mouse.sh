#!/bin/bash
# Real mouse events, not script calls: xdotool drags and clicks in the
# viewer's window under a virtual X display while a script waits, and the
# results are saved. A drag with the paint tool must change the density; a
# click with the features tool must add one feature edge.
# Arguments: VIEWER MESH WORK. Exits 77 (skipped) without xdotool.
set -eu
viewer=$1 mesh=$2 work=$3
command -v xdotool > /dev/null || { echo "xdotool is not installed: skipped"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
printf '%s\n' \
  "frames 20" \
  "save-density $work/before.ply" \
  "save-features $work/f_before.txt" \
  "tool paint" \
  "brush raise 0.12 1.0" \
  "wait-file $work/painted 60" \
  "save-density $work/after.ply" \
  "tool features" \
  "wait-file $work/clicked 60" \
  "save-features $work/f_after.txt" > "$work/script.txt"

# The viewer and the mouse under one display; the script waits for each
# file before it saves what the mouse did.
xvfb-run -a -s "-screen 0 1280x720x24" bash -c '
  viewer=$0 mesh=$1 work=$2
  "$viewer" "$mesh" -n 300 --script "$work/script.txt" > "$work/viewer.log" 2>&1 &
  pid=$!
  window=$(timeout 60 xdotool search --sync --pid "$pid" | head -1)
  sleep 2
  xdotool mousemove --window "$window" 800 360 mousedown 1
  for x in 810 820 830 840 850 860; do xdotool mousemove --window "$window" $x 360; sleep 0.05; done
  xdotool mouseup 1
  sleep 0.5
  touch "$work/painted"
  sleep 1
  xdotool mousemove --window "$window" 830 300 click 1
  sleep 0.5
  touch "$work/clicked"
  wait $pid
' "$viewer" "$mesh" "$work" || { cat "$work/viewer.log"; echo "the viewer failed"; exit 1; }

for f in before.ply after.ply f_before.txt f_after.txt; do
  [ -f "$work/$f" ] || { cat "$work/viewer.log"; echo "the script did not write $f"; exit 1; }
done
if cmp -s "$work/before.ply" "$work/after.ply"; then
  echo "a drag with the paint tool left the density as it was"; exit 1
fi
before=$(grep -vc '^#' "$work/f_before.txt" || true)
after=$(grep -vc '^#' "$work/f_after.txt" || true)
if [ "$after" -ne $((before + 1)) ]; then
  echo "a click with the features tool gave $after feature edges from $before (expected one more)"; exit 1
fi
echo "real mouse: the drag painted the density, the click made $before feature edges $after"
