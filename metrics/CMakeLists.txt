add_library(valvesph_metrics
  src/stress.cpp src/statistics.cpp src/time_series.cpp src/wall_shear.cpp src/plane_flux.cpp
  src/orifice.cpp src/coaptation.cpp src/separation.cpp src/separation_metrics.cpp src/metric_sheet.cpp src/curves.cpp src/step_data.cpp
  src/leaflet_metrics.cpp src/flow_metrics.cpp src/valve_cycle_metrics.cpp src/wall_metrics.cpp src/metrics_stage.cpp
  src/auto_planes.cpp src/line_probe.cpp src/line_metrics.cpp)
target_include_directories(valvesph_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_metrics PUBLIC valvesph_core Eigen3::Eigen)

add_executable(valvesph-metrics src/metrics_main.cpp)
target_link_libraries(valvesph-metrics PRIVATE valvesph_metrics)
