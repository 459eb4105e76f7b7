# Fluid validation against analytic and published references (label validation).
valvesph_add_test(NAME solver_validation_poiseuille LABEL validation
  SOURCES test_poiseuille.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_hydrostatic LABEL validation
  SOURCES test_hydrostatic.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_dambreak LABEL validation
  SOURCES test_dambreak.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_womersley LABEL validation
  SOURCES test_womersley.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_channel_mass_balance LABEL validation
  SOURCES test_channel_mass_balance.cpp LIBS valvesph_solver TIMEOUT 200)
# mDBC robustness (an impact DBC does not survive) and resume: no reference, label integration.
valvesph_add_test(NAME solver_mdbc_impact_resume LABEL integration
  SOURCES test_mdbc.cpp LIBS valvesph_solver TIMEOUT 200)
valvesph_add_test(NAME solver_validation_wss_pipe LABEL validation
  SOURCES test_wss_pipe.cpp LIBS valvesph_solver valvesph_particle_gen TIMEOUT 200)
valvesph_add_test(NAME solver_validation_rigid_body LABEL validation
  SOURCES test_rigid_body.cpp LIBS valvesph_solver TIMEOUT 200)
