# Replays viewer scripts under a virtual X display: paint the density at
# the centre of the view, undo and redo, run to the end, save the points.
# Checks that undo gives the density back bit for bit, that the painted
# density differs, and that the sample is denser where it was painted.
# Arguments: VIEWER, MESH, WORK, PYTHON, CHECKER (points_near.py).
find_program(XVFB_RUN xvfb-run REQUIRED)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(assets "${MESH}" DIRECTORY)  # the other bundled meshes

# The x y z of point `index` in the lines of an .xyz file (weights and
# capacities, which follow, change with the neighbours).
function(point_xyz lines index out)
  list(GET ${lines} ${index} line)
  string(REGEX MATCH "^[^ ]+ [^ ]+ [^ ]+" xyz "${line}")
  set(${out} "${xyz}" PARENT_SCOPE)
endfunction()

# Fails unless point `index` has the same x y z, to the bit, in both files.
function(expect_same_point file_a file_b index what)
  file(STRINGS "${file_a}" lines_a)
  file(STRINGS "${file_b}" lines_b)
  point_xyz(lines_a ${index} a)
  point_xyz(lines_b ${index} b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${what} moved point ${index}: ${a} -> ${b}")
  endif()
endfunction()
file(WRITE "${WORK}/paint.txt" "
frames 20
save-density ${WORK}/before.ply
brush raise 0.12 1.0
paint 830 360 835 360 840 360
save-density ${WORK}/painted.ply
undo
save-density ${WORK}/undone.ply
redo
colour density
run-to-end 250
frames 30
save-points ${WORK}/points.xyz
screenshot ${WORK}/painted.png
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 600 --script ${WORK}/paint.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn-viewer --script failed (${rc}):\n${out}\n${err}")
endif()
foreach(f before painted undone points.xyz painted.png)
  if(f MATCHES "\\.")
    set(path "${WORK}/${f}")
  else()
    set(path "${WORK}/${f}.ply")
  endif()
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "the script did not write ${path}:\n${out}\n${err}")
  endif()
endforeach()
file(SHA256 "${WORK}/before.ply" before)
file(SHA256 "${WORK}/painted.ply" painted)
file(SHA256 "${WORK}/undone.ply" undone)
if(before STREQUAL painted)
  message(FATAL_ERROR "painting left the density as it was")
endif()
if(NOT before STREQUAL undone)
  message(FATAL_ERROR "undo did not give the density back bit for bit")
endif()
if(NOT out MATCHES "phase done")
  message(FATAL_ERROR "the run did not end:\n${out}")
endif()
if(NOT out MATCHES "painted 3 dabs, the first at ([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)")
  message(FATAL_ERROR "no stroke painted:\n${out}")
endif()
set(p ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3})
# The brush reaches 0.12 of the diagonal (sphere966: radius 10, diagonal
# 34.6, so about 4.2); count within 3 of its centre and of the far side.
execute_process(COMMAND ${PYTHON} ${CHECKER} ${WORK}/points.xyz ${p} 3.0
                RESULT_VARIABLE rc OUTPUT_VARIABLE counts ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT counts MATCHES "near ([0-9]+) mirror ([0-9]+)")
  message(FATAL_ERROR "points_near.py failed (${rc}): ${counts} ${err}")
endif()
set(near ${CMAKE_MATCH_1})
set(mirror ${CMAKE_MATCH_2})
math(EXPR needed "${mirror} * 3 / 2")
if(near LESS_EQUAL needed)
  message(FATAL_ERROR "the painted region holds ${near} points, the far side ${mirror}: not denser where painted")
endif()
message(STATUS "painted region ${near} points, far side ${mirror}; ${out}")

# A script with a mistake is refused before any window opens, in one line
# that names the file and the line.
file(WRITE "${WORK}/bad.txt" "frames 2\npaint 10\n")
execute_process(COMMAND ${VIEWER} ${MESH} --script ${WORK}/bad.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 60)
string(STRIP "${err}" err)
if(rc EQUAL 0 OR NOT err MATCHES "^ccbn-viewer: ${WORK}/bad.txt: line 2: paint takes pairs" OR err MATCHES "\n")
  message(FATAL_ERROR "a bad script gave rc ${rc} and: ${err}")
endif()

# A pinned point stays where it was through the whole run, bit for bit,
# while the others move; undo takes back an unpin and a second pin.
file(WRITE "${WORK}/pin.txt" "
frames 20
pin 830 360
unpin 830 360
undo
pin 1000 250
undo
frames 5
save-points ${WORK}/pin_before.xyz
run-to-end 250
save-points ${WORK}/pin_after.xyz
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --script ${WORK}/pin.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT out MATCHES "pinned ([0-9]+)" OR NOT out MATCHES "phase done")
  message(FATAL_ERROR "the pin script failed (${rc}):\n${out}\n${err}")
endif()
string(REGEX MATCH "pinned ([0-9]+)" _ "${out}")
set(pinned ${CMAKE_MATCH_1})
string(REGEX MATCHALL "viewer: pinned [0-9]+" pins "${out}")
list(GET pins 1 second)
string(REPLACE "viewer: pinned " "" second "${second}")
expect_same_point("${WORK}/pin_before.xyz" "${WORK}/pin_after.xyz" ${pinned} "the run of a pinned point")
file(STRINGS "${WORK}/pin_before.xyz" before_lines)
file(STRINGS "${WORK}/pin_after.xyz" after_lines)
set(moved 0)
foreach(i RANGE 0 299)
  point_xyz(before_lines ${i} b)
  point_xyz(after_lines ${i} a)
  if(NOT a STREQUAL b)
    math(EXPR moved "${moved} + 1")
  endif()
endforeach()
if(moved LESS 290)
  message(FATAL_ERROR "only ${moved} of the 299 free points moved")
endif()
point_xyz(before_lines ${second} b)
point_xyz(after_lines ${second} a)
if(a STREQUAL b)
  message(FATAL_ERROR "point ${second}, pinned and then undone, did not move")
endif()
message(STATUS "pinned point ${pinned} stayed; ${moved} others moved, ${second} among them (its pin undone)")

# A saved session reopens to the same points, weights and capacities, bit
# for bit, and ccbn sample --session runs it in batch with the pin held.
file(WRITE "${WORK}/save.txt" "
frames 10
brush raise 0.1 1
paint 830 360
pin 900 300
run-to-end 250
frames 5
save-session ${WORK}/session.json
save-points ${WORK}/saved.xyz
save-points ${WORK}/saved.ply
remesh
remesh-colour angle
frames 40
save-remesh ${WORK}/viewer_remesh.off
screenshot ${WORK}/remesh.png
# At 1280x720 every tab of the sidebar fits, unclipped and unscrolled, in
# this fullest state: a run ended, a cell picked and pinned, a remesh made.
pick 900 300
tab mesh
expect-fit
tab run
expect-fit
tab tune
expect-fit
tab edit
expect-fit
tab view
expect-fit
screenshot ${WORK}/tab_view.png
")
file(WRITE "${WORK}/open.txt" "
open-session ${WORK}/session.json
frames 10
save-points ${WORK}/reopened.xyz
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --script ${WORK}/save.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
set(out_save "${out}")
string(REGEX MATCH "pinned ([0-9]+)" _ "${out}")
set(pinned ${CMAKE_MATCH_1})
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/session.json" OR "${pinned}" STREQUAL "")
  message(FATAL_ERROR "saving a session failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} --script ${WORK}/open.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "reopening the session failed (${rc}):\n${out}\n${err}")
endif()
file(SHA256 "${WORK}/saved.xyz" saved)
file(SHA256 "${WORK}/reopened.xyz" reopened)
if(NOT saved STREQUAL reopened)
  message(FATAL_ERROR "the reopened session's points, weights or capacities differ from the saved ones")
endif()
# The window's way, in the background, from another mesh: the same points.
file(WRITE "${WORK}/open_bg.txt" "
background-loads on
open-session ${WORK}/session.json
wait-load 120
frames 10
save-points ${WORK}/reopened_bg.xyz
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${assets}/eight.off -n 200 --script ${WORK}/open_bg.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
file(SHA256 "${WORK}/reopened_bg.xyz" reopened_bg)
if(NOT rc EQUAL 0 OR NOT out MATCHES "open-session: loading in the background.*loaded after [0-9]+ frames"
   OR NOT saved STREQUAL reopened_bg)
  message(FATAL_ERROR "the session reopened in the background from eight.off differs from the saved one (${rc}):\n${out}\n${err}")
endif()
# The run had ended: the session says so, and reopens ended, not in a new weight phase.
file(READ "${WORK}/session.json" session)
string(JSON saved_phase GET "${session}" progress phase)
if(NOT saved_phase STREQUAL "done" OR NOT out MATCHES "phase done")
  message(FATAL_ERROR "the session saved phase '${saved_phase}'; reopened:\n${out}")
endif()
execute_process(COMMAND ${CCBN} sample --session ${WORK}/session.json -o ${WORK}/batch.xyz --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn sample --session failed (${rc}): ${err}")
endif()
expect_same_point("${WORK}/saved.xyz" "${WORK}/batch.xyz" ${pinned} "ccbn sample --session, with the point pinned,")
# ... and a batch run of an ended session takes no step: every point as saved.
file(STRINGS "${WORK}/saved.xyz" saved_lines)
file(STRINGS "${WORK}/batch.xyz" batch_lines)
list(LENGTH saved_lines count)
math(EXPR last "${count} - 1")
foreach(i RANGE 0 ${last} 37)
  expect_same_point("${WORK}/saved.xyz" "${WORK}/batch.xyz" ${i} "ccbn sample --session of an ended run")
endforeach()
message(STATUS "the session reopened bit for bit and ended; its batch run kept pin ${pinned}")
string(REGEX MATCHALL "the [A-Za-z]+ tab fits" fitted "${out_save}")
list(LENGTH fitted fitted_tabs)
if(NOT fitted_tabs EQUAL 5)
  message(FATAL_ERROR "${fitted_tabs} of the 5 tabs checked their fit:\n${out_save}")
endif()

# The viewer's remesh of the shown points is ccbn remesh --points of them, byte for byte.
if(NOT out_save MATCHES "remesh 300 vertices 596 triangles genus 0 kept" OR NOT EXISTS "${WORK}/remesh.png")
  message(FATAL_ERROR "the viewer's remesh of 300 points on a sphere is not closed genus 0:\n${out_save}")
endif()
execute_process(COMMAND ${CCBN} remesh ${MESH} --points ${WORK}/saved.ply -o ${WORK}/cli_remesh.off --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
file(SHA256 "${WORK}/viewer_remesh.off" viewer_remesh)
file(SHA256 "${WORK}/cli_remesh.off" cli_remesh)
if(NOT rc EQUAL 0 OR NOT viewer_remesh STREQUAL cli_remesh)
  message(FATAL_ERROR "the viewer's remesh differs from ccbn remesh --points of the same points (${rc}): ${err}")
endif()
message(STATUS "the viewer's remesh is ccbn remesh's, byte for byte")

# Points moved, added and deleted: n follows, undo puts a deleted point
# back, and a point dragged and then pinned ends the run where it was put.
file(WRITE "${WORK}/points.txt" "
frames 10
drag 830 360 900 300
frames 40
pin 900 300
add 700 400
delete 1000 250
undo
run-to-end 250
save-points ${WORK}/edited.xyz
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --script ${WORK}/points.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT out MATCHES "moved ([0-9]+) to ([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)")
  message(FATAL_ERROR "the point script failed (${rc}):\n${out}\n${err}")
endif()
set(dragged ${CMAKE_MATCH_1})
set(target ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} ${CMAKE_MATCH_4})
if(NOT out MATCHES "viewer: pinned ${dragged}\n" OR NOT out MATCHES "phase done step [0-9]+ n 301 ")
  message(FATAL_ERROR "the dragged point ${dragged} was not the one pinned, or n is not 300 + 1 added:\n${out}")
endif()
file(STRINGS "${WORK}/edited.xyz" lines)
list(LENGTH lines count)
if(NOT count EQUAL 301)
  message(FATAL_ERROR "${count} points saved, not 301")
endif()
# The cursor's surface point comes from the float depth buffer: the point
# is on the surface within 1e-3 of it.
execute_process(COMMAND ${PYTHON} ${CHECKER} ${WORK}/edited.xyz ${target} 1e-3 OUTPUT_VARIABLE counts)
if(NOT counts MATCHES "near 1 ")
  message(FATAL_ERROR "no point ended where point ${dragged} was dragged and pinned (${target}): ${counts}")
endif()
message(STATUS "dragged point ${dragged} stayed where it was put; n 301")

# Feature edges on a CAD part: detected by angle, one toggled by a click,
# undo gives the edges back exactly, and a session keeps the drawn edges.
file(WRITE "${WORK}/features.txt" "
frames 10
features-auto 60
save-features ${WORK}/f_auto.txt
toggle-edge 830 360
save-features ${WORK}/f_toggled.txt
undo
save-features ${WORK}/f_undone.txt
redo
frames 20
save-session ${WORK}/f_session.json
apply
save-features ${WORK}/f_applied.txt
mesh-features auto:60
apply
save-features ${WORK}/f_replaced.txt
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${assets}/fandisk.off -n 600
                        --script ${WORK}/features.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT out MATCHES "toggled edge [0-9]+ [0-9]+")
  message(FATAL_ERROR "the feature script failed (${rc}):\n${out}\n${err}")
endif()
file(SHA256 "${WORK}/f_auto.txt" auto_edges)
file(SHA256 "${WORK}/f_undone.txt" undone_edges)
if(NOT auto_edges STREQUAL undone_edges)
  message(FATAL_ERROR "undo did not give the detected feature edges back")
endif()
file(STRINGS "${WORK}/f_auto.txt" auto_lines)
file(STRINGS "${WORK}/f_toggled.txt" toggled_lines)
list(LENGTH auto_lines before)
list(LENGTH toggled_lines after)
math(EXPR change "${after} - ${before}")
if(NOT (change EQUAL 1 OR change EQUAL -1) OR before LESS 100)
  message(FATAL_ERROR "a click toggled ${change} edges of ${before}")
endif()
file(READ "${WORK}/f_session.json" session)
string(JSON saved_edges LENGTH "${session}" feature_edges)
math(EXPR redone "${after} - 1")  # the feature file's first line is a comment
if(NOT saved_edges EQUAL redone)
  message(FATAL_ERROR "the session holds ${saved_edges} feature edges, the redone state ${redone}")
endif()
# The mesh panel's Apply keeps the drawn edges while its features field is
# as loaded ("none" here: the edges came from the Features panel), and takes
# the field once it is changed (auto:60 gives the detected edges again).
file(SHA256 "${WORK}/f_toggled.txt" toggled_edges)
file(SHA256 "${WORK}/f_applied.txt" applied_edges)
if(NOT applied_edges STREQUAL toggled_edges)
  message(FATAL_ERROR "Apply did not keep the drawn feature edges")
endif()
file(SHA256 "${WORK}/f_replaced.txt" replaced_edges)
if(NOT replaced_edges STREQUAL auto_edges)
  message(FATAL_ERROR "Apply with the features field changed to auto:60 did not give the detected edges")
endif()
math(EXPR detected "${before} - 1")
message(STATUS "feature edges: ${detected} detected, one toggled, undo exact, ${saved_edges} in the session")

# The file dialog: from the Mesh tab's "..." beside the file field, into a
# sub-folder, a click on a mesh and OK load it (a finer mesh, to tell them
# apart); the dialog lists only meshes, and browsing a field the shown tab
# does not have fails with one line.
file(MAKE_DIRECTORY "${WORK}/browse/sub")
file(WRITE "${WORK}/browse/notes.txt" "not a mesh")
execute_process(COMMAND ${CCBN} subdivide ${MESH} --levels 1 -o ${WORK}/browse/sub/finer.off
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn subdivide failed: ${err}")
endif()
file(WRITE "${WORK}/browse.txt" "
frames 5
tab mesh
browse file
browse-folder ${WORK}/browse
browse-pick sub
browse-pick finer.off
browse-ok
frames 10
screenshot ${WORK}/browsed.png
")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --script ${WORK}/browse.txt
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
string(REGEX MATCH "mesh_triangles ([0-9]+)" _ "${out}")
if(NOT rc EQUAL 0 OR NOT CMAKE_MATCH_1 EQUAL 7392 OR NOT out MATCHES "file dialog in ${WORK}/browse/sub")
  message(FATAL_ERROR "the file dialog did not load ${WORK}/browse/sub/finer.off (${rc}):\n${out}\n${err}")
endif()
# Fails unless the viewer refuses `script` with an error matching `reason`.
function(expect_script_refused script reason what)
  file(WRITE "${WORK}/refused.txt" "${script}")
  execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --script ${WORK}/refused.txt
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
  if(rc EQUAL 0 OR NOT err MATCHES "${reason}")
    message(FATAL_ERROR "${what} (${rc}):\n${err}")
  endif()
endfunction()
expect_script_refused("tab mesh\nbrowse-pick notes.txt\n" "no file dialog is open" "browse-pick without a dialog was not refused")
expect_script_refused("tab mesh\nbrowse file\nbrowse-folder ${WORK}/browse\nbrowse-pick notes.txt\n" "shows no 'notes.txt'"
                      "the mesh dialog offered a text file")
message(STATUS "the file dialog opened ${WORK}/browse/sub/finer.off (7392 triangles) and offered no text file")

# Runs `script` in the viewer on MESH with -n `n`; fails with `what` unless
# it succeeds, its output matches `pattern` and the points it saves to
# WORK/`name`.xyz are `count`.
function(expect_script_points name n script pattern count what)
  file(WRITE "${WORK}/${name}.txt" "${script}")
  execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n ${n} --script ${WORK}/${name}.txt
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 180)
  set(saved 0)
  if(EXISTS "${WORK}/${name}.xyz")
    file(STRINGS "${WORK}/${name}.xyz" lines)
    list(LENGTH lines saved)
  endif()
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${pattern}" OR NOT saved EQUAL count)
    message(FATAL_ERROR "${what} (exit ${rc}, ${saved} points):\n${out}\n${err}")
  endif()
endfunction()

# The Load button's way: the mesh is read and its run set up in the
# background while frames go on; the frame after, the new mesh is shown.
expect_script_points(loaded 300 "
frames 3
load ${assets}/eight.off
wait-load 120
frames 3
save-points ${WORK}/loaded.xyz
" "loaded after [0-9]+ frames: [^\n]* mesh_triangles 634" 300 "the background load did not show eight.off with 300 points")
expect_script_refused("load ${WORK}/no-such.off\nwait-load\n" "refused.txt: line 2: .*no-such.off"
                      "a background load of a missing file did not fail with its reason")
message(STATUS "a background load showed eight.off; one of a missing file failed with its reason")

# Apply in the background: the same mesh again with the panel's fields, and a new run of n points.
expect_script_points(applied 250 "
frames 3
background-loads on
apply
wait-load 120
frames 3
save-points ${WORK}/applied.xyz
" "apply: loading in the background.*loaded after [0-9]+ frames" 250
  "Apply in the background did not show the mesh again with its 250 points")
message(STATUS "a session reopened in the background from eight.off bit for bit; Apply in the background")

# The Run tab's Reset: a count the mesh can take gives that many new
# points; one it cannot is refused with the reason (it used to be cut to
# 2,000,000 without a word).
expect_script_points(reset 300 "
frames 3
reset 450
run-to-end 120
save-points ${WORK}/reset.xyz
" "phase done" 450 "reset 450 did not give 450 points")
expect_script_refused("reset 2500000\n" "refused.txt: line 1: reset: -n: 2500000 points are more than this mesh \\([0-9]+ vertices\\) can hold"
                      "a reset to more points than the mesh takes was not refused with its reason")
# Counts that are no count at all are refused as the script is read, as -n is.
expect_script_refused("reset 0\n" "refused.txt: line 1: the number of points must be at least 1"
                      "a reset to no points was not refused with its reason")
expect_script_refused("reset 1.5\n" "refused.txt: line 1: '1.5' is not a whole number"
                      "a reset to 1.5 points was not refused with its reason")
# With no mesh open, what needs one is refused with the reason (a reset
# used to crash, the density and feature files were silently not written,
# a run-to-end waited its whole time limit).
foreach(action_reason "reset 100|reset: no mesh is open" "apply|apply: no mesh is open" "start|no mesh is open to run"
                      "run-to-end 100|no mesh is open to run"
                      "save-density ${WORK}/none.ply|none.ply: no mesh open" "load-density ${WORK}/none.ply|none.ply: no mesh open"
                      "save-features ${WORK}/none.txt|none.txt: no mesh open" "load-features ${WORK}/none.txt|none.txt: no mesh open")
  string(REPLACE "|" ";" pair "${action_reason}")
  list(GET pair 0 action)
  list(GET pair 1 reason)
  file(WRITE "${WORK}/no_mesh.txt" "${action}\n")
  execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} --script ${WORK}/no_mesh.txt
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
  if(rc EQUAL 0 OR NOT err MATCHES "no_mesh.txt: line 1: [^\n]*${reason}")
    message(FATAL_ERROR "'${action}' with no mesh open was not refused with its reason (${rc}):\n${err}")
  endif()
endforeach()
message(STATUS "reset 450 gave 450 points; 2500000, 0 and 1.5 were refused with the reason")
