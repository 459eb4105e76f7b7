# A fake stage executable honouring the stage contract, for testing the driver without the
# real stages; linked under each stage's name in a temporary bin folder by the tests.
add_executable(valvesph_fake_stage fake_stage.cpp)
target_link_libraries(valvesph_fake_stage PRIVATE valvesph_core)

valvesph_add_test(NAME test_pipelines LABEL unit
  SOURCES test_cohort.cpp test_run_case.cpp test_status.cpp test_batch.cpp test_cli.cpp
  LIBS valvesph_pipelines)
add_dependencies(test_pipelines valvesph_fake_stage valvesph)
