#!/bin/bash
# Real mouse events, not script calls: xdotool drags and clicks in the
# viewer's window under a virtual X display while a script waits, and the
# results are saved. A drag with the paint tool must change the density; a
# click with the features tool must add one feature edge; a click on the
# "..." beside the mesh file field opens the file dialog, Escape closes it,
# and a double click on a mesh in it loads that mesh.
# Arguments: VIEWER MESH WORK. Exits 77 (skipped) without xdotool.
set -eu
viewer=$1 mesh=$2 work=$3
command -v xdotool > /dev/null || { echo "xdotool is not installed: skipped"; exit 77; }
# One attempt: the viewer under its own display, driven by the mouse, and
# what it saved checked.
attempt() {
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
    "frames 2" \
    "save-features $work/ready_features.txt" \
    "wait-file $work/clicked 60" \
    "save-features $work/f_after.txt" \
    "tool camera" \
    "tab mesh" \
    "frames 2" \
    "save-features $work/ready_tab.txt" \
    "wait-file $work/browsed 60" \
    "expect-dialog open" \
    "wait-file $work/escaped 60" \
    "expect-dialog closed" \
    "wait-file $work/reopened 60" \
    "browse-folder $work/meshes" \
    "frames 2" \
    "save-features $work/ready_folder.txt" \
    "wait-file $work/chosen 60" \
    "frames 5" \
    "expect-dialog closed" > "$work/script.txt"
  mkdir -p "$work/meshes"
  cp "$(dirname "$mesh")/eight.off" "$work/meshes/"  # 634 triangles, to tell it from $mesh

  # The viewer and the mouse under one display; the script waits for each
  # file before it saves what the mouse did, and the mouse for each ready_*
  # file the script writes once the window shows what the next click aims at
  # (on a loaded machine a fixed sleep was sometimes too short).
  xvfb-run -a -s "-screen 0 1280x720x24" bash -c '
    viewer=$0 mesh=$1 work=$2
    ready() { timeout 60 bash -c "until [ -e \"$1\" ]; do sleep 0.1; done"; }
    "$viewer" "$mesh" -n 300 --script "$work/script.txt" > "$work/viewer.log" 2>&1 &
    pid=$!
    window=$(timeout 60 xdotool search --sync --pid "$pid" | head -1)
    sleep 2
    xdotool mousemove --window "$window" 800 360 mousedown 1
    for x in 810 820 830 840 850 860; do xdotool mousemove --window "$window" $x 360; sleep 0.05; done
    xdotool mouseup 1
    sleep 0.5
    touch "$work/painted"
    ready "$work/ready_features.txt"
    xdotool mousemove --window "$window" 830 300 click 1
    sleep 0.5
    touch "$work/clicked"
    ready "$work/ready_tab.txt"
    xdotool mousemove --window "$window" 237 130 click 1
    sleep 0.5
    touch "$work/browsed"
    sleep 0.5
    xdotool keydown Escape; sleep 0.1; xdotool keyup Escape  # held as a hand holds it
    sleep 0.5
    touch "$work/escaped"
    sleep 0.5
    xdotool mousemove --window "$window" 237 130 click 1
    sleep 0.5
    touch "$work/reopened"
    ready "$work/ready_folder.txt"
    xdotool mousemove --window "$window" 360 226 click --repeat 2 --delay 80 1
    sleep 0.5
    touch "$work/chosen"
    wait $pid
  ' "$viewer" "$mesh" "$work" || { cat "$work/viewer.log"; echo "the viewer failed"; return 1; }

  for f in before.ply after.ply f_before.txt f_after.txt; do
    [ -f "$work/$f" ] || { cat "$work/viewer.log"; echo "the script did not write $f"; return 1; }
  done
  if cmp -s "$work/before.ply" "$work/after.ply"; then
    echo "a drag with the paint tool left the density as it was"; return 1
  fi
  before=$(grep -vc '^#' "$work/f_before.txt" || true)
  after=$(grep -vc '^#' "$work/f_after.txt" || true)
  if [ "$after" -ne $((before + 1)) ]; then
    echo "a click with the features tool gave $after feature edges from $before (expected one more)"; return 1
  fi
  grep -q "file dialog in $work/meshes" "$work/viewer.log" && grep -q "mesh_triangles 634 " "$work/viewer.log" || {
    cat "$work/viewer.log"; echo "a double click in the file dialog did not load $work/meshes/eight.off"; return 1; }
  echo "real mouse: the drag painted the density, the click made $before feature edges $after, the file dialog opened, closed on Escape and loaded a double-clicked mesh"
}

# Now and then the double click in the dialog loads nothing: 1 run in 5 to
# 10 on this 2-core machine's slow hours, with the viewer of 728a5ea as with
# later ones, the dialog on screen as expected. Not explained yet; ImGui takes
# two clicks as one double click only within 0.3 s, and frames of 270 ms
# occur. So one more attempt; a broken feature fails both.
attempt && exit 0
echo "retrying once"
attempt
