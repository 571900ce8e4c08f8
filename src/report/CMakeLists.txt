# Figures and reports of `ccbn compare`: CPU-drawn plots and spectrum
# pictures (PNG through render/image), Markdown. No GL calls.
add_library(ccbn_report STATIC
  canvas.cpp
  color_bar_labels.cpp
  compare_report.cpp
  line_plot.cpp
  spectrum_picture.cpp)
target_include_directories(ccbn_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ccbn_report PUBLIC ccbn_core ccbn_render PRIVATE ccbn::stb)
ccbn_warnings(ccbn_report)
