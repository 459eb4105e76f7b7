# Leaflet mechanics tests (library valvesph_structure, added by solver/CMakeLists.txt).
if(NOT TARGET valvesph_structure)
  return()
endif()

valvesph_add_test(NAME test_structure LABEL unit
  SOURCES test_neo_hookean.cpp test_tlsph.cpp test_mitral_model.cpp
  LIBS valvesph_structure)

valvesph_add_test(NAME test_structure_validation LABEL validation
  SOURCES test_cantilever_plate.cpp test_block_collision.cpp
  LIBS valvesph_structure valvesph_particle_gen TIMEOUT 600)

valvesph_add_test(NAME test_structure_patch LABEL validation
  SOURCES test_clamped_patch.cpp
  LIBS valvesph_structure valvesph_particle_gen TIMEOUT 600)

valvesph_add_test(NAME test_structure_integration LABEL integration
  SOURCES test_mitral_synthetic_run.cpp
  LIBS valvesph_structure TIMEOUT 600)

valvesph_add_test(NAME bench_structure LABEL bench
  SOURCES bench_structure.cpp
  LIBS valvesph_structure TIMEOUT 600)

valvesph_add_test(NAME test_structure_fit LABEL unit SOURCES test_power_law_fit.cpp)
