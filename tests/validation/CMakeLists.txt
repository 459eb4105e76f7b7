# Fluid validation against analytic and published references (label validation).
valvesph_add_test(NAME solver_validation_poiseuille LABEL validation
  SOURCES test_poiseuille.cpp LIBS valvesph_solver TIMEOUT 200)
