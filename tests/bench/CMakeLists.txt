# Speed benchmarks (label bench, run on demand: ctest -L bench).
valvesph_add_test(NAME solver_bench_dambreak LABEL bench
  SOURCES bench_dambreak.cpp LIBS valvesph_solver TIMEOUT 1200)
valvesph_add_test(NAME solver_bench_aortic_arch LABEL bench
  SOURCES bench_aortic_arch.cpp LIBS valvesph_solver TIMEOUT 1200)
