valvesph_add_test(NAME solver_engine_tests LABEL unit
  SOURCES test_particle_store.cpp test_cell_grid.cpp test_kernel.cpp test_integrator.cpp
  LIBS valvesph_solver)
