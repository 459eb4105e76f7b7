valvesph_add_test(NAME solver_engine_tests LABEL unit
  SOURCES test_particle_store.cpp test_cell_grid.cpp test_kernel.cpp test_integrator.cpp
          test_inflow.cpp test_neighbour_select.cpp test_fluid_pairs.cpp test_wall_density.cpp
          test_fluid_section.cpp
  LIBS valvesph_solver)
valvesph_add_test(NAME solver_engine_checklist_tests LABEL unit
  SOURCES test_engine_checklists.cpp)
valvesph_add_test(NAME solver_womersley_tests LABEL unit
  SOURCES test_womersley_profile.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_open_boundary_tests LABEL unit
  SOURCES test_open_boundary.cpp test_open_boundary_transfer.cpp test_ghost_fit_pair.cpp
  LIBS valvesph_solver)
valvesph_add_test(NAME solver_stage_tests LABEL integration
  SOURCES test_solve_stage.cpp LIBS valvesph_core TIMEOUT 200)
add_dependencies(solver_stage_tests valvesph-solve)
valvesph_add_test(NAME solver_open_boundary_stage_tests LABEL integration
  SOURCES test_open_boundary_stage.cpp LIBS valvesph_core TIMEOUT 200)
add_dependencies(solver_open_boundary_stage_tests valvesph-solve)
valvesph_add_test(NAME solver_wall_leak_tests LABEL unit
  SOURCES test_wall_leak.cpp LIBS valvesph_solver)
add_dependencies(solver_wall_leak_tests valvesph-solve)
valvesph_add_test(NAME solver_particle_shifting_tests LABEL unit
  SOURCES test_particle_shifting.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_validation_open_boundary_backflow LABEL validation
  SOURCES test_open_boundary_backflow.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_open_boundary_backflow_3d LABEL validation
  SOURCES test_open_boundary_backflow_3d.cpp LIBS valvesph_solver TIMEOUT 300)
valvesph_add_test(NAME solver_wall_mdbc_tests LABEL unit
  SOURCES test_wall_mdbc.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_wall_mdbc_stage_tests LABEL integration
  SOURCES test_wall_mdbc_stage.cpp LIBS valvesph_core TIMEOUT 200)
add_dependencies(solver_wall_mdbc_stage_tests valvesph-solve)
valvesph_add_test(NAME solver_validation_windkessel LABEL validation SOURCES test_windkessel_analytic.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_validation_sps LABEL validation SOURCES test_sps_analytic.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_rigid_body_tests LABEL unit
  SOURCES test_rigid_body.cpp LIBS valvesph_solver)
valvesph_add_test(NAME solver_mechanical_valve_stage_tests LABEL integration
  SOURCES test_mechanical_valve_stage.cpp LIBS valvesph_core valvesph_particle_gen TIMEOUT 200)
add_dependencies(solver_mechanical_valve_stage_tests valvesph-solve)
