include(GoogleTest)

add_executable(ccbn_tests
  test_analysis.cpp
  test_baselines.cpp
  test_density.cpp
  test_density_painting.cpp
  test_features.cpp
  test_huge_pages.cpp
  test_input_precision.cpp
  test_mesh_loading.cpp
  test_point_set_io.cpp
  test_optimizer.cpp
  test_newton_direction.cpp
  test_newton_trial_weights.cpp
  test_breadth_first_numbering.cpp
  test_single_precision_factor.cpp
  test_weight_system_solver.cpp
  test_two_domain_factor.cpp
  test_remesh.cpp
  test_restricted_power_diagram.cpp
  test_owner_envelope.cpp
  test_power_tree.cpp
  test_candidate_grid.cpp
  test_session_file.cpp
  test_rpd_threads.cpp
  test_spatial_order.cpp
  test_surface_projector.cpp)
# OpenMesh: an independent reader the mesh loading tests compare with.
target_link_libraries(ccbn_tests PRIVATE ccbn_core ccbn::openmesh ccbn::cholmod TBB::tbb GTest::gtest_main)
target_compile_definitions(ccbn_tests PRIVATE
  CCBN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  CCBN_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
ccbn_warnings(ccbn_tests)
gtest_discover_tests(ccbn_tests DISCOVERY_TIMEOUT 60)

# Tests of concurrent code, also run under ThreadSanitizer by .ci/run.
add_executable(ccbn_threaded_tests
  test_background_release.cpp
  test_live_optimization.cpp)
target_link_libraries(ccbn_threaded_tests PRIVATE ccbn_core ccbn_live GTest::gtest_main)
ccbn_warnings(ccbn_threaded_tests)
gtest_discover_tests(ccbn_threaded_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threaded)

# Headless pictures through OSMesa.
add_executable(ccbn_render_tests
  test_headless_rendering.cpp
  test_preview_mesh.cpp)
target_link_libraries(ccbn_render_tests PRIVATE ccbn_core ccbn_scene ccbn_headless GTest::gtest_main)
ccbn_warnings(ccbn_render_tests)
gtest_discover_tests(ccbn_render_tests DISCOVERY_TIMEOUT 60)

# The command line binary fed broken files, awkward outputs and signals.
add_executable(ccbn_cli_tests test_cli_hostile_inputs.cpp)
target_link_libraries(ccbn_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(ccbn_cli_tests PRIVATE CCBN_BINARY="$<TARGET_FILE:ccbn>"
  CCBN_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(ccbn_cli_tests ccbn)
ccbn_warnings(ccbn_cli_tests)
gtest_discover_tests(ccbn_cli_tests DISCOVERY_TIMEOUT 60)

# The viewer's plain-C++ parts: its file dialog's folder listing, what it remembers and its frame log.
if(TARGET ccbn_viewer_files)
  add_executable(ccbn_viewer_tests test_folder_listing.cpp test_frame_log.cpp)
  target_link_libraries(ccbn_viewer_tests PRIVATE ccbn_viewer_files GTest::gtest_main)
  ccbn_warnings(ccbn_viewer_tests)
  gtest_discover_tests(ccbn_viewer_tests DISCOVERY_TIMEOUT 60)
endif()

# The window under a virtual X display.
if(TARGET ccbn-viewer)
  add_test(NAME viewer_window_under_xvfb
    COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:ccbn-viewer> -DMESH=${PROJECT_SOURCE_DIR}/assets/sphere966.off
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_window.png -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_window.cmake)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME viewer_scripts_edit_the_sample
      COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:ccbn-viewer> -DMESH=${PROJECT_SOURCE_DIR}/assets/sphere966.off
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/viewer_script_work -DPYTHON=${Python3_EXECUTABLE}
              -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/points_near.py -DCCBN=$<TARGET_FILE:ccbn>
              -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_script.cmake)
  endif()
  # Real mouse events (xdotool) in the window: a paint drag, a feature click.
  add_test(NAME viewer_real_mouse
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_mouse.sh $<TARGET_FILE:ccbn-viewer>
            ${PROJECT_SOURCE_DIR}/assets/sphere966.off ${CMAKE_CURRENT_BINARY_DIR}/viewer_mouse_work)
  # Alone: concurrent xvfb-run -a can race for one display, and a second
  # viewer there would take the clicks.
  set_tests_properties(viewer_real_mouse PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
  add_test(NAME viewer_headless_fallback
    COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:ccbn-viewer> -DMESH=${PROJECT_SOURCE_DIR}/assets/sphere966.off
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fallback_work -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_headless_fallback.cmake)
endif()

# The Python module with Debian's pytest, from the build tree; the Dask test
# starts a LocalCluster of two worker processes.
if(TARGET ccbn_python)
  foreach(suite module dask)
    add_test(NAME python_${suite}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CCBN_BINARY=$<TARGET_FILE:ccbn>;CCBN_ASSETS=${PROJECT_SOURCE_DIR}/assets"
      TIMEOUT 600)
  endforeach()
endif()

# The script that tells the viewer's slow frames from the host's freezes
# (frame_freezes.py), on a made-up profile: Debian's Python and pytest, no module.
if(Python_EXECUTABLE)
  add_test(NAME frame_freezes_script
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_frame_freezes.py)
endif()

# The installed C++ package, as a user's project finds and links it (not
# under sanitizers, whose flags an outside project does not get).
if(NOT CCBN_SANITIZE)
  add_test(NAME cpp_package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_work -DMESH=${PROJECT_SOURCE_DIR}/assets/sphere966.off
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer.cmake)
  set_tests_properties(cpp_package_consumer PROPERTIES TIMEOUT 600)
endif()

# The command line, run as a user would (exit codes, one-line errors, JSON).
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -DCCBN=$<TARGET_FILE:ccbn> -DASSETS=${PROJECT_SOURCE_DIR}/assets
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_end_to_end.cmake)

add_test(NAME cli_evaluation
  COMMAND ${CMAKE_COMMAND} -DCCBN=$<TARGET_FILE:ccbn> -DASSETS=${PROJECT_SOURCE_DIR}/assets
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_evaluation_work -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evaluation.cmake)

# The architecture rule: the core library never includes GL, GLFW or ImGui.
add_test(NAME no_gl_in_core
  COMMAND ${CMAKE_COMMAND} -DCORE=${PROJECT_SOURCE_DIR}/src/core -P ${CMAKE_CURRENT_SOURCE_DIR}/no_gl_in_core.cmake)
