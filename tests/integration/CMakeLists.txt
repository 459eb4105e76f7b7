# The pipeline end to end: driver logic on fake stages (always), the real stages where built.
valvesph_add_test(NAME test_pipeline_integration LABEL integration
  SOURCES test_reruns.cpp test_cohort_engines.cpp test_kill_resume.cpp
  LIBS valvesph_pipelines TIMEOUT 300)
add_dependencies(test_pipeline_integration valvesph_fake_stage valvesph)
target_include_directories(test_pipeline_integration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../pipelines)

valvesph_add_test(NAME test_pipeline_real LABEL integration
  SOURCES test_real_stages.cpp test_solver_stop_resume.cpp LIBS valvesph_pipelines TIMEOUT 900)
add_dependencies(test_pipeline_real valvesph)
target_include_directories(test_pipeline_real PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../pipelines)

# The shipped mitral phantom through a whole cycle against the paper, the guideline and its own
# repeatability (label validation).
valvesph_add_test(NAME test_mitral_phantom_cycle LABEL validation
  SOURCES test_mitral_phantom_cycle.cpp LIBS valvesph_pipelines TIMEOUT 900)
add_dependencies(test_mitral_phantom_cycle valvesph)
target_include_directories(test_mitral_phantom_cycle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../pipelines)

# The FDA benchmark nozzle example (examples/fda_nozzle), coarse and shortened, against the
# published PIV and wall pressure (label validation).
valvesph_add_test(NAME test_fda_nozzle LABEL validation
  SOURCES test_fda_nozzle.cpp LIBS valvesph_pipelines TIMEOUT 400)
add_dependencies(test_fda_nozzle valvesph valvesph-segment valvesph-particles valvesph-solve
  valvesph-metrics)
target_include_directories(test_fda_nozzle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../pipelines)
