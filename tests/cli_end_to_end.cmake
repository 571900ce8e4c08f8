# Runs the ccbn command line as a user would and checks what it prints,
# writes and returns. Arguments: CCBN (binary), ASSETS, WORK (scratch folder).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include(${CMAKE_CURRENT_LIST_DIR}/cmake_checks.cmake)

# JSON output with every key, and the capacities file in input order.
execute_process(COMMAND ${CCBN} rpd ${ASSETS}/sphere966.off --random 500 --seed 3 --json --cells-out ${WORK}/cells.txt
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn rpd failed (${rc}): ${err}")
endif()
foreach(key n mass sum_capacity capacity_rel_std empty_cells seconds)
  expect_contains("${out}" "\"${key}\"" "rpd --json")
endforeach()
string(JSON n GET "${out}" n)
string(JSON mass GET "${out}" mass)
string(JSON sum GET "${out}" sum_capacity)
if(NOT n EQUAL 500)
  message(FATAL_ERROR "expected n = 500, got ${n}")
endif()
file(STRINGS ${WORK}/cells.txt cells)
list(LENGTH cells lines)
if(NOT lines EQUAL 500)
  message(FATAL_ERROR "cells-out has ${lines} lines, expected 500")
endif()

# ccbn bench rpd names the sites it timed: the random ones, or a file's.
execute_process(COMMAND ${CCBN} bench rpd ${ASSETS}/sphere966.off --random 300 --runs 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn bench rpd failed (${rc}): ${err}")
endif()
expect_contains("${out}" "n=300 " "bench rpd --random 300")
file(WRITE ${WORK}/bench_sites.xyz "0 0 10\n0 0 -10\n10 0 0\n-10 0 0\n0 10 0\n")
foreach(format text json)
  set(json_flag "")
  if(format STREQUAL "json")
    set(json_flag --json)
  endif()
  execute_process(COMMAND ${CCBN} bench rpd ${ASSETS}/sphere966.off --points ${WORK}/bench_sites.xyz --runs 1 ${json_flag}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ccbn bench rpd --points failed (${rc}): ${err}")
  endif()
  if(format STREQUAL "json")
    string(JSON n GET "${out}" n)
    if(NOT n EQUAL 5)
      message(FATAL_ERROR "bench rpd --points --json: n = ${n}, expected 5")
    endif()
  else()
    expect_contains("${out}" "n=5 " "bench rpd --points (5 sites)")
  endif()
endforeach()

# Points given as a file reproduce the same diagram as the sites they hold.
file(WRITE ${WORK}/pts.xyz "0 0 10\n0 0 -10\n10 0 0\n-10 0 0\n0 10 0\n0 -10 0\n")
execute_process(COMMAND ${CCBN} rpd ${ASSETS}/sphere966.off --points ${WORK}/pts.xyz --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn rpd --points failed: ${err}")
endif()
string(JSON n GET "${out}" n)
string(JSON std GET "${out}" capacity_rel_std)
if(NOT n EQUAL 6 OR std GREATER 0.02)
  message(FATAL_ERROR "six axis sites on the sphere: n=${n}, rel std ${std} (expected about equal cells)")
endif()

# Bad input: non-zero exit, one line naming the file, no output file written.
file(WRITE ${WORK}/bad.off "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n")
foreach(args "rpd;${WORK}/bad.off;--random;10" "rpd;${WORK}/missing.off;--random;10"
             "rpd;${ASSETS}/sphere966.off;--points;${WORK}/missing.xyz"
             "rpd;${ASSETS}/sphere966.off")
  execute_process(COMMAND ${CCBN} ${args} --cells-out ${WORK}/never.txt
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "expected failure for: ${args}")
  endif()
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(NOT newline EQUAL -1 OR err STREQUAL "")
    message(FATAL_ERROR "expected one error line for ${args}, got:\n${err}")
  endif()
  if(EXISTS ${WORK}/never.txt)
    message(FATAL_ERROR "a failed run left an output file: ${args}")
  endif()
endforeach()
message(STATUS "cli end-to-end checks passed")

# ccbn sample: a double-precision PLY that ccbn rpd reads back with the
# reported capacity error, and a report with the history.
execute_process(COMMAND ${CCBN} sample ${ASSETS}/sphere966.off -n 300 --seed 2 -o ${WORK}/s.ply --report ${WORK}/s.json --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ccbn sample failed (${rc}): ${err}")
endif()
file(READ ${WORK}/s.json report)
string(JSON reported GET "${report}" capacity_rel_std)
string(JSON rows LENGTH "${report}" history)
string(JSON converged GET "${report}" converged)
# Every row of the history shows a diagram, and line-search halvings cost more.
string(JSON diagrams GET "${report}" iterations diagrams)
if(NOT converged OR rows LESS 5 OR reported GREATER 1e-6 OR diagrams LESS rows)
  message(FATAL_ERROR "report: converged=${converged} rows=${rows} diagrams=${diagrams} capacity_rel_std=${reported}")
endif()
execute_process(COMMAND ${CCBN} rpd ${ASSETS}/sphere966.off --points ${WORK}/s.ply --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JSON measured GET "${out}" capacity_rel_std)
math(EXPR dummy "0")
if(NOT rc EQUAL 0 OR measured GREATER 1e-6)
  message(FATAL_ERROR "rpd of the sampled points: rc=${rc} capacity_rel_std=${measured} (report ${reported}) ${err}")
endif()
file(READ ${WORK}/s.ply header LIMIT 300)
expect_contains("${header}" "binary_little_endian" "sample PLY")
expect_contains("${header}" "property double weight" "sample PLY")
expect_contains("${header}" "property double capacity" "sample PLY")

# Bad sampling arguments: one line, non-zero, no output.
foreach(args "-n;0" "-n;10;--alpha1;-1" "-n;10;--vertex-step;newton" "-n;10;--capacity-tol;nan")
  execute_process(COMMAND ${CCBN} sample ${ASSETS}/sphere966.off ${args} -o ${WORK}/never.ply --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(rc EQUAL 0 OR NOT newline EQUAL -1 OR EXISTS ${WORK}/never.ply)
    message(FATAL_ERROR "sample ${args}: rc=${rc}, stderr:\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${CCBN} sample ${ASSETS}/sphere966.off -n 10 -o ${WORK}/no/such/dir/x.ply --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "sample into a missing folder succeeded")
endif()
message(STATUS "sample end-to-end checks passed")

# Multi-capacity: the output carries each point's class and target.
execute_process(COMMAND ${CCBN} sample ${ASSETS}/sphere966.off -n 200 --classes 1:2 --class-shares 3:1 -o ${WORK}/mc.ply --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ ${WORK}/mc.ply header LIMIT 400)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sample --classes failed (${rc}): ${err}")
endif()
expect_contains("${header}" "property int class" "multi-capacity PLY")
expect_contains("${header}" "property double target" "multi-capacity PLY")
execute_process(COMMAND ${CCBN} sample ${ASSETS}/sphere966.off -n 20 --classes 1:0 -o ${WORK}/never.ply --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR EXISTS ${WORK}/never.ply)
  message(FATAL_ERROR "--classes 1:0 was accepted")
endif()
