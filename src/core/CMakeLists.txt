# The core library: geometry, restricted power diagram, sampling, I/O.
# No GL, GLFW or ImGui here (checked by the test no_gl_in_core).
add_library(ccbn_core STATIC
  analysis/capacity_statistics.cpp
  analysis/dda_spectrum.cpp
  analysis/pair_correlation.cpp
  analysis/point_set_analysis.cpp
  analysis/radial_power_measures.cpp
  analysis/spacing_statistics.cpp
  analysis/valence_histogram.cpp
  features/feature_curves.cpp
  features/feature_snapping.cpp
  density/density_field.cpp
  density/density_painter.cpp
  edit/density_editor.cpp
  edit/edit_history.cpp
  edit/feature_editor.cpp
  density/local_feature_size.cpp
  io/analysis_report.cpp
  io/mesh_ply_writer.cpp
  io/optimizer_report.cpp
  io/input_file.cpp
  io/obj_format.cpp
  io/off_format.cpp
  io/ply_format.cpp
  io/ply_mesh.cpp
  io/soup_checks.cpp
  io/stl_format.cpp
  io/text_lines.cpp
  io/triangle_mesh_writer.cpp
  io/point_set_io.cpp
  io/sample_output.cpp
  io/remesh_report.cpp
  io/session_file.cpp
  mesh/mesh_edges.cpp
  mesh/mesh_loader.cpp
  mesh/mesh_subdivision.cpp
  mesh/mesh_topology.cpp
  mesh/polygon_triangulation.cpp
  mesh/surface_mesh.cpp
  optimize/capacity_optimizer.cpp
  optimize/lbfgs_memory.cpp
  optimize/newton_direction.cpp
  optimize/newton_trial_weights.cpp
  optimize/breadth_first_numbering.cpp
  optimize/single_precision_factor.cpp
  optimize/level_set_split.cpp
  optimize/two_domain_factor.cpp
  optimize/weight_system_solver.cpp
  optimize/optimizer_param_table.cpp
  optimize/optimizer_params.cpp
  optimize/randomness_phase.cpp
  optimize/variational_sampler.cpp
  optimize/vertex_phase.cpp
  optimize/weight_phase.cpp
  remesh/cgal_surface_mesh.cpp
  remesh/facing_power_diagram.cpp
  remesh/hausdorff_distance.cpp
  remesh/isotropic_remeshing_baseline.cpp
  remesh/points_on_curves.cpp
  remesh/remesh_measures.cpp
  remesh/remesh_repair.cpp
  remesh/restricted_triangulation.cpp
  remesh/surface_remeshing.cpp
  remesh/triangle_mesh_topology.cpp
  remesh/triangle_quality.cpp
  rpd/candidate_grid.cpp
  rpd/clip_polygon.cpp
  rpd/lifted_sites.cpp
  rpd/owner_envelope.cpp
  rpd/polygon_integrals.cpp
  rpd/power_tree.cpp
  rpd/regular_triangulation_neighbourhoods.cpp
  rpd/restricted_power_diagram.cpp
  rpd/site_neighbourhoods.cpp
  rpd/triangle_clipper.cpp
  sampling/farthest_point_optimization.cpp
  sampling/maximal_poisson_disk.cpp
  sampling/point_classes.cpp
  sampling/random_surface_points.cpp
  sampling/sample_elimination.cpp
  sampling/sampling_method.cpp
  sampling/surface_location.cpp
  sampling/surface_sampling.cpp
  spatial/morton_order.cpp
  spatial/point_tree.cpp
  spatial/surface_projector.cpp
  util/interruption.cpp
  util/output_files.cpp
  util/huge_pages.cpp
  util/memory_reuse.cpp
  util/parse_number.cpp
  util/symmetric_product.cpp)
add_library(ccbn::core ALIAS ccbn_core)
set_target_properties(ccbn_core PROPERTIES EXPORT_NAME core OUTPUT_NAME ccbn_core)
target_include_directories(ccbn_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ccbn>)
target_link_libraries(ccbn_core PUBLIC Eigen3::Eigen TBB::tbb nlohmann_json::nlohmann_json PRIVATE nanoflann::nanoflann CGAL::CGAL CGAL::TBB_support ccbn::cholmod)
ccbn_warnings(ccbn_core)

# The installed package: find_package(ccbn) gives ccbn::core (no GL in it).
install(TARGETS ccbn_core EXPORT ccbnTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ccbn FILES_MATCHING PATTERN "*.h")
install(EXPORT ccbnTargets NAMESPACE ccbn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ccbn)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/third_party/cmake/ccbnConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ccbnConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ccbn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ccbnConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ccbnConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ccbnConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/third_party/cmake/CcbnCholmod.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ccbn)
