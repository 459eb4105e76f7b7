# The SPH engine (store, neighbours, kernel, integrator), the fluid, and valvesph-solve.
add_library(valvesph_solver
  src/particle_store.cpp src/cell_grid.cpp src/neighbour_list.cpp src/kernel_correction.cpp src/system.cpp
  src/integrator.cpp
  src/fluid/fluid_model.cpp src/fluid/fluid_pairs.cpp src/fluid/terms.cpp src/fluid/turbulence_sps_dalrymple_rogers2006.cpp
  src/fluid/wall_shear_stress.cpp src/fluid/wall_leak.cpp src/fluid/wall_collision.cpp src/fluid/particle_shifting.cpp src/fluid/wall_mdbc.cpp
  src/inflow/waveform.cpp src/inflow/windkessel_rcr.cpp
  src/inflow/bessel.cpp src/inflow/womersley.cpp
  src/boundary/opening.cpp src/boundary/ghost_extrapolation.cpp src/boundary/buffer_transfer.cpp
  src/boundary/buffer_columns.cpp
  src/boundary/open_boundary_model.cpp src/boundary/case_conditions.cpp
  src/rigid/rigid_body.cpp src/rigid/mechanical_valve.cpp)
target_include_directories(valvesph_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_solver PUBLIC valvesph_core OpenMP::OpenMP_CXX)
target_compile_options(valvesph_solver PRIVATE $<$<CONFIG:Release>:-O3>)
# sqrt without errno, so the pair loops vectorise (results unchanged).
set_source_files_properties(src/fluid/fluid_pairs.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The neighbour loops' weights too (no trap handling either: the kernel's select vectorises).
set_source_files_properties(src/boundary/ghost_extrapolation.cpp src/fluid/particle_shifting.cpp
  src/fluid/turbulence_sps_dalrymple_rogers2006.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

# Leaflet mechanics (owned by the structure engineer) builds on the engine.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/structure/CMakeLists.txt)
  add_subdirectory(structure)
endif()

target_sources(valvesph_solver PRIVATE
  src/run/checkpoint.cpp src/run/run_loop.cpp src/run/solver_stage.cpp src/run/fluid_schema.cpp src/run/fluid_run.cpp)

add_executable(valvesph-solve app/main.cpp app/scenarios.cpp)
target_link_libraries(valvesph-solve PRIVATE valvesph_solver)
install(TARGETS valvesph-solve RUNTIME DESTINATION bin)
if(TARGET valvesph_structure)
  target_link_libraries(valvesph-solve PRIVATE valvesph_structure)
endif()
