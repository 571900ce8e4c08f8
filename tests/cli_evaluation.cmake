# The evaluation commands as a user runs them: sample --method for the
# baselines, analyze, and compare's report. Arguments: CCBN, ASSETS, WORK.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include(${CMAKE_CURRENT_LIST_DIR}/cmake_checks.cmake)

function(expect_one_line_failure what)
  execute_process(COMMAND ${CCBN} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" newline)
  if(rc EQUAL 0 OR NOT newline EQUAL -1 OR err STREQUAL "")
    message(FATAL_ERROR "${what}: expected a non-zero exit and one error line, got ${rc}:\n${err}")
  endif()
endfunction()

set(SPHERE ${ASSETS}/sphere966.off)

# Each baseline writes exactly n points and a report with the measures.
foreach(method random poisson cvt capcvt)
  execute_process(COMMAND ${CCBN} sample ${SPHERE} -n 150 --method ${method} -o ${WORK}/${method}.ply
                          --report ${WORK}/${method}.json --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sample --method ${method} failed (${rc}): ${err}")
  endif()
  file(READ ${WORK}/${method}.json report)
  string(JSON points GET "${report}" analysis points)
  string(JSON name GET "${report}" method)
  if(NOT points EQUAL 150 OR NOT name STREQUAL method)
    message(FATAL_ERROR "${method}: report says ${points} points of ${name}")
  endif()
endforeach()

# analyze reads the points back and finds what sample reported.
execute_process(COMMAND ${CCBN} analyze ${SPHERE} --points ${WORK}/cvt.ply --json ${WORK}/analysis.json
                        --spectrum ${WORK}/spectrum.png --radial-csv ${WORK}/radial.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "analyze failed (${rc}): ${err}")
endif()
expect_contains("${out}" "capacity rel std" "analyze output")
file(READ ${WORK}/analysis.json analysis)
file(READ ${WORK}/cvt.json sampled)
string(JSON a GET "${analysis}" capacity_rel_std)
string(JSON b GET "${sampled}" analysis capacity_rel_std)
# Both from the same points (written in double precision) and the same diagram.
if(NOT a EQUAL b)
  message(FATAL_ERROR "analyze capacity std ${a} differs from sample's ${b}")
endif()
file(STRINGS ${WORK}/radial.csv radial)
list(LENGTH radial rows)
if(rows LESS 100 OR NOT EXISTS ${WORK}/spectrum.png)
  message(FATAL_ERROR "analyze: radial.csv has ${rows} rows; spectrum.png present: ${WORK}/spectrum.png")
endif()

# compare writes the report, the figures and the CSVs.
execute_process(COMMAND ${CCBN} compare ${SPHERE} -n 300 --methods ccbn,cvt,random --sweep 100,300
                        --out ${WORK}/compare --size 320x240
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compare failed (${rc}): ${err}")
endif()
expect_contains("${err}" "[9/9]" "compare progress")
file(READ ${WORK}/compare/report.md md)
foreach(row "| ccbn |" "| cvt |" "| random |" "radial_power.png" "capacity_vs_n.png" "ccbn_cells.png")
  expect_contains("${md}" "${row}" "report.md")
endforeach()
foreach(file radial_power.png anisotropy.png capacity_vs_n.png ccbn_spectrum.png cvt_cells.png random.ply
             radial_power.csv anisotropy.csv capacity_vs_n.csv summary.csv pair_correlation.png pair_correlation.csv
             time_vs_n.png time_vs_n.csv ccbn_points.png)
  if(NOT EXISTS ${WORK}/compare/${file})
    message(FATAL_ERROR "compare did not write ${file}")
  endif()
endforeach()
file(STRINGS ${WORK}/compare/summary.csv summary)
list(GET summary 1 ccbn_row)
list(GET summary 2 cvt_row)
string(REPLACE "," ";" ccbn_row "${ccbn_row}")
string(REPLACE "," ";" cvt_row "${cvt_row}")
list(GET ccbn_row 3 ccbn_std)  # method, points, seconds, capacity_rel_std, ...
list(GET cvt_row 3 cvt_std)
# if(LESS) compares as floating point, exponents included.
if(NOT ccbn_std LESS 1e-6 OR NOT cvt_std GREATER 1e-3)
  message(FATAL_ERROR "capacity std: ccbn ${ccbn_std}, cvt ${cvt_std} (expected < 1e-6 and > 1e-3)")
endif()

# compare --paper: uniform and adaptive sections, every method, a point set
# from a file as one more column, and the paper's claims.
execute_process(COMMAND ${CCBN} sample ${SPHERE} -n 200 --method poisson -o ${WORK}/other.ply --quiet)
execute_process(COMMAND ${CCBN} compare ${SPHERE} -n 200 --paper --sweep 100,200 --points other=${WORK}/other.ply
                        --out ${WORK}/paper --size 160x120 --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compare --paper failed (${rc}): ${err}")
endif()
file(READ ${WORK}/paper/report.md md)
foreach(text "## uniform density" "## lfs density" "| mps |" "| fpo |" "| other |" "time_vs_n.png" "## Claims"
             "FPO has the best spacing" "adaptive/mps_points.png")
  expect_contains("${md}" "${text}" "compare --paper report.md")
endforeach()
foreach(file uniform/fpo_cells.png adaptive/mps.ply adaptive/other_spectrum.png uniform/time_vs_n.csv adaptive/summary.csv)
  if(NOT EXISTS ${WORK}/paper/${file})
    message(FATAL_ERROR "compare --paper did not write ${file}")
  endif()
endforeach()
expect_one_line_failure("bad --points" compare ${SPHERE} -n 10 --sweep none --points "no name" --out ${WORK}/never)
expect_one_line_failure("--points name taken" compare ${SPHERE} -n 10 --sweep none --points ccbn=${WORK}/other.ply --out ${WORK}/never)

# ccbn density writes a mesh whose density the other commands read back.
execute_process(COMMAND ${CCBN} density ${ASSETS}/bunny00.off --mode lfs:50 -o ${WORK}/bunny_lfs.ply
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "density failed (${rc}): ${err}")
endif()
expect_contains("${err}" "(ratio 50)" "density summary")
execute_process(COMMAND ${CCBN} rpd ${WORK}/bunny_lfs.ply --random 300 --json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JSON mass GET "${out}" mass)
execute_process(COMMAND ${CCBN} rpd ${ASSETS}/bunny00.off --density lfs:50 --random 300 --json OUTPUT_VARIABLE direct)
string(JSON direct_mass GET "${direct}" mass)
if(NOT rc EQUAL 0 OR NOT mass EQUAL direct_mass)
  message(FATAL_ERROR "the exported density integrates to ${mass}, the direct one to ${direct_mass}")
endif()

# Sharp features: the report counts the curves, corners and feature points.
execute_process(COMMAND ${CCBN} sample ${ASSETS}/joint.off -n 600 --features auto -o ${WORK}/joint.ply
                        --report ${WORK}/joint.json --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sample --features auto failed (${rc}): ${err}")
endif()
file(READ ${WORK}/joint.json report)
string(JSON corners GET "${report}" features corners)
string(JSON corner_points GET "${report}" features corner_points)
string(JSON gap GET "${report}" features largest_gap_over_spacing)
if(NOT corners EQUAL corner_points OR corners EQUAL 0 OR NOT gap LESS 2)
  message(FATAL_ERROR "joint features: ${corner_points} of ${corners} corners held, largest gap ${gap} spacings")
endif()

# Bad requests fail with one line and write nothing.
expect_one_line_failure("unknown method" sample ${SPHERE} -n 10 --method lloyd -o ${WORK}/never.ply)
expect_one_line_failure("classes with a baseline" sample ${SPHERE} -n 10 --method cvt --classes 1:2 -o ${WORK}/never.ply)
expect_one_line_failure("bad sweep" compare ${SPHERE} -n 10 --sweep 10,x --out ${WORK}/never)
expect_one_line_failure("missing points" analyze ${SPHERE} --points ${WORK}/missing.ply)
expect_one_line_failure("bad feature angle" sample ${SPHERE} -n 10 --features auto:200 -o ${WORK}/never.ply)
expect_one_line_failure("features with a baseline" sample ${ASSETS}/joint.off -n 10 --method cvt --features auto -o ${WORK}/never.ply)
expect_one_line_failure("bad density ratio" sample ${SPHERE} -n 10 --density lfs:0 -o ${WORK}/never.ply)
expect_one_line_failure("density not to PLY" density ${SPHERE} --mode lfs -o ${WORK}/never.txt)
expect_one_line_failure("output folder is a file" compare ${SPHERE} -n 10 --sweep none --out ${WORK}/cvt.ply)
if(EXISTS ${WORK}/never.ply OR EXISTS ${WORK}/never)
  message(FATAL_ERROR "a failed command left an output behind")
endif()
