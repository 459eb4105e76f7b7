add_library(valvesph_pgen_testsynth STATIC synth.cpp)
target_link_libraries(valvesph_pgen_testsynth PUBLIC valvesph_particle_gen)
valvesph_add_test(NAME test_particle_gen LABEL unit
  SOURCES test_leaflets.cpp test_lumen.cpp LIBS valvesph_pgen_testsynth TIMEOUT 120)
valvesph_add_test(NAME test_particle_gen_stage LABEL integration
  SOURCES test_stage.cpp LIBS valvesph_pgen_testsynth TIMEOUT 300)
add_dependencies(test_particle_gen_stage valvesph-particles)
valvesph_add_test(NAME bench_particle_gen LABEL bench
  SOURCES bench_fluid.cpp LIBS valvesph_pgen_testsynth TIMEOUT 600)
