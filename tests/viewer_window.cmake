# Starts the viewer in a virtual X display, runs frames, and checks the
# screenshot shows the mesh and the panel. Arguments: VIEWER, MESH, OUT.
find_program(XVFB_RUN xvfb-run REQUIRED)
set(frame_log "${OUT}.frames.csv")
file(REMOVE "${OUT}" "${frame_log}")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --frames 120 --screenshot ${OUT}
                        --pick 640 360 --frame-log ${frame_log}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn-viewer failed (${rc}):\n${err}")
endif()
if(NOT EXISTS "${OUT}")
  message(FATAL_ERROR "no screenshot written:\n${err}")
endif()
file(SIZE "${OUT}" size)
if(size LESS 20000)
  message(FATAL_ERROR "screenshot too small to show a mesh and a panel (${size} bytes)")
endif()
# The frame log: the load (frame -1), then the 120 frames in order.
file(STRINGS "${frame_log}" rows)
list(LENGTH rows row_count)
list(GET rows 1 header)
list(GET rows 2 load)
math(EXPR last_index "${row_count} - 1")
list(GET rows ${last_index} last)
math(EXPR last_frame "${row_count} - 4")
if(NOT header STREQUAL "frame,start_s,ms" OR NOT load MATCHES "^-1,[0-9]+\\.[0-9][0-9][0-9][0-9][0-9][0-9],[0-9]+\\.[0-9][0-9][0-9]$"
   OR row_count LESS 123 OR NOT last MATCHES "^${last_frame},")
  message(FATAL_ERROR "the frame log is not the load and the frames in order (${row_count} rows):\n${header}\n${load}\n${last}")
endif()
# A frame log whose folder is missing is refused before any window opens.
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --frames 10
                        --frame-log ${OUT}.no-such-folder/frames.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
string(STRIP "${err}" err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "^ccbn-viewer: .*no-such-folder/frames.csv" OR err MATCHES "\n")
  message(FATAL_ERROR "a frame log in a missing folder gave rc ${rc} and: ${err}")
endif()
# The optimizer ran on its thread while the frames were drawn.
string(REGEX MATCH "step ([0-9]+)" step "${out}")
if(NOT CMAKE_MATCH_1 OR CMAKE_MATCH_1 LESS 1)
  message(FATAL_ERROR "the optimizer did not advance during the frames:\n${out}")
endif()
# The mesh panel describes the mesh it shows (it once showed 0 of everything).
if(NOT out MATCHES "mesh_vertices 926 mesh_triangles 1848")
  message(FATAL_ERROR "the viewer's mesh statistics are not the sphere's 926 vertices and 1848 triangles:\n${out}")
endif()
# A click at the centre of the window lands on the sphere and picks a cell.
if(NOT out MATCHES "picked ([0-9]+) at 640,360")
  message(FATAL_ERROR "a click at the centre of the view picked no cell:\n${out}")
endif()
message(STATUS "viewer screenshot ${size} bytes; ${out}")

# With the panels at a chosen size: the PNG has that size, whatever the window's.
set(sized "${OUT}.sized.png")
file(REMOVE "${sized}")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" ${VIEWER} ${MESH} -n 300 --frames 10 --paused
                        --screenshot ${sized} --screenshot-size 1000x600
                        --pick 1270 700
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT EXISTS "${sized}")
  message(FATAL_ERROR "ccbn-viewer --screenshot-size failed (${rc}):\n${err}")
endif()
if(NOT out MATCHES "picked -1 at 1270,700")
  message(FATAL_ERROR "a click on the background picked a cell:\n${out}")
endif()
file(READ "${sized}" header HEX OFFSET 16 LIMIT 8)  # the PNG IHDR: width, height (big-endian)
if(NOT header STREQUAL "000003e800000258")
  message(FATAL_ERROR "the screenshot with panels is not 1000x600 (IHDR ${header})")
endif()
file(SIZE "${sized}" sized_bytes)
if(sized_bytes LESS 20000)
  message(FATAL_ERROR "the 1000x600 screenshot is too small to show a mesh and a panel (${sized_bytes} bytes)")
endif()
