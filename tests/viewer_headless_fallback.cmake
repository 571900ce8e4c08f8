# The README's first command on a machine without a display: the viewer says
# so and writes a snapshot and a point set. Arguments: VIEWER, MESH, WORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${VIEWER} ${MESH}
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "viewer without display failed (${rc}):\n${err}")
endif()
string(FIND "${err}" "no display" said)
if(said EQUAL -1)
  message(FATAL_ERROR "the viewer did not say there is no display:\n${err}")
endif()
foreach(f ccbn-snapshot.png ccbn-points.ply)
  if(NOT EXISTS "${WORK}/${f}")
    message(FATAL_ERROR "missing ${f}:\n${err}")
  endif()
endforeach()
file(READ "${WORK}/ccbn-snapshot.png" magic LIMIT 4 HEX)
if(NOT magic STREQUAL "89504e47")
  message(FATAL_ERROR "ccbn-snapshot.png is not a PNG (${magic})")
endif()
file(READ "${WORK}/ccbn-points.ply" header LIMIT 200)
string(FIND "${header}" "element vertex 2000" count)
if(count EQUAL -1)
  message(FATAL_ERROR "ccbn-points.ply does not hold 2000 points:\n${header}")
endif()

# A bad -n is refused in one line, before the fallback says it samples, as
# the command line refuses it, and leaves no file.
file(REMOVE "${WORK}/ccbn-snapshot.png" "${WORK}/ccbn-points.ply")
foreach(bad "100000000000|more than ccbn takes" "-10000000000|at least 1" "1e4|not a whole number")
  string(REPLACE "|" ";" bad "${bad}")
  list(GET bad 0 n)
  list(GET bad 1 reason)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${VIEWER} ${MESH} -n ${n}
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
  string(STRIP "${err}" err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "^ccbn-viewer: -n: .*${reason}" OR err MATCHES "\n")
    message(FATAL_ERROR "-n ${n} gave rc ${rc} and: ${err}")
  endif()
endforeach()
# Without a display there are no frames: --frame-log is refused, not ignored.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${VIEWER} ${MESH}
                        --frame-log "${WORK}/frames.csv"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
string(STRIP "${err}" err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "^ccbn-viewer: --frame-log: without a display" OR err MATCHES "\n")
  message(FATAL_ERROR "--frame-log without a display gave rc ${rc} and: ${err}")
endif()
if(EXISTS "${WORK}/ccbn-snapshot.png" OR EXISTS "${WORK}/ccbn-points.ply" OR EXISTS "${WORK}/frames.csv")
  message(FATAL_ERROR "a refused -n or --frame-log left a file")
endif()
message(STATUS "headless fallback wrote its snapshot and point set")
