# x86-64-v3 (AVX2, FMA, BMI2): the solver's pair loops run ~30 % faster (tests/structure
# bench_structure). On by default where the build host's CPU has it; the binaries then need such
# a CPU (every x86-64 since ~2015). -DVALVESPH_X86_64_V3=OFF builds for any x86-64. Floating-point
# contraction stays off (as in ISO C++ mode), so the arithmetic is the same in both builds.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
check_cxx_source_runs(
  "int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") &&
   __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }"
  VALVESPH_HOST_X86_64_V3)
unset(CMAKE_REQUIRED_FLAGS)
option(VALVESPH_X86_64_V3 "build for x86-64-v3 (AVX2) CPUs" ${VALVESPH_HOST_X86_64_V3})
if(VALVESPH_X86_64_V3)
  add_compile_options(-march=x86-64-v3 -ffp-contract=off)
endif()
message(STATUS "valvesph: x86-64-v3 (AVX2) build: ${VALVESPH_X86_64_V3}")
