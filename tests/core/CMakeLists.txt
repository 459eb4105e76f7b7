valvesph_add_test(NAME test_core LABEL unit
  SOURCES test_units.cpp test_config.cpp test_manifest.cpp test_atomic.cpp test_particles.cpp
          test_case_stage.cpp test_stage_scratch.cpp test_log.cpp test_h5.cpp test_point_grid.cpp
          test_csv.cpp test_centreline_csv.cpp test_process.cpp test_schema_binding.cpp
  LIBS valvesph_core)
