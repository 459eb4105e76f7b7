# Speed benchmarks (label bench, run on demand: ctest -L bench).
valvesph_add_test(NAME solver_bench_dambreak LABEL bench
  SOURCES bench_dambreak.cpp LIBS valvesph_solver TIMEOUT 1200)
