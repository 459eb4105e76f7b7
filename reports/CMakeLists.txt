# Reports: library valvesph_reports (no VTK), valvesph-report, and valvesph-render (the only
# target linking VTK's rendering; run under xvfb-run when there is no display).
add_library(valvesph_reports
  src/metrics_data.cpp src/reference_ranges.cpp src/svg_plot.cpp src/html.cpp
  src/case_data.cpp src/solver_data.cpp src/pictures.cpp
  src/case_context.cpp src/report_findings.cpp src/report_paper.cpp src/leaflet_surface.cpp src/flow_picture.cpp src/pdf.cpp src/report_metrics.cpp src/report_plots.cpp src/report_pictures.cpp src/report_compare.cpp
  src/report_provenance.cpp src/report.cpp src/report_stage.cpp src/cohort.cpp
  src/cohort_main.cpp)
target_include_directories(valvesph_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_reports PUBLIC valvesph_core PRIVATE Eigen3::Eigen CLI11::CLI11)

add_executable(valvesph-report src/report_main.cpp)
target_link_libraries(valvesph-report PRIVATE valvesph_reports)

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOLegacy IOImage IOXML
             FiltersCore FiltersPoints
             RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType)
add_executable(valvesph-render render/render_main.cpp)
target_link_libraries(valvesph-render PRIVATE valvesph_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS valvesph-render MODULES ${VTK_LIBRARIES})
add_dependencies(valvesph-report valvesph-render)
