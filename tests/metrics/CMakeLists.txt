valvesph_add_test(NAME test_metrics_math LABEL unit
  SOURCES test_stress.cpp test_wall_shear.cpp test_time_series.cpp test_plane_flux.cpp
          test_orifice.cpp test_coaptation.cpp test_separation.cpp
  LIBS valvesph_metrics)
valvesph_add_test(NAME test_metrics_stage LABEL integration
  SOURCES test_metrics_stage.cpp synthetic_results.cpp
  LIBS valvesph_metrics valvesph_reports)
valvesph_add_test(NAME bench_metrics LABEL bench
  SOURCES bench_metrics.cpp synthetic_results.cpp
  LIBS valvesph_metrics)
