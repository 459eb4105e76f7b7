find_package(Threads REQUIRED)
add_library(valvesph_pipelines
  src/stages.cpp src/record.cpp src/run_case.cpp src/status.cpp
  src/cohort.cpp src/batch.cpp src/out_layout.cpp src/case_lock.cpp)
target_include_directories(valvesph_pipelines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_pipelines PUBLIC valvesph_core Threads::Threads)

add_executable(valvesph src/main.cpp)
target_link_libraries(valvesph PRIVATE valvesph_pipelines CLI11::CLI11)
target_compile_definitions(valvesph PRIVATE
  VALVESPH_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../examples")

install(TARGETS valvesph RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../examples/ DESTINATION share/valvesph/examples)
install(FILES Snakefile DESTINATION share/valvesph/pipelines)
install(DIRECTORY profiles slurm DESTINATION share/valvesph/pipelines)
