# Tests mirror the tree; labels: unit, integration, validation, bench (run on demand).
set(VALVESPH_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "shared data folder (optional)")

# valvesph_add_test(NAME name SOURCES ... LIBS ... LABEL label [TIMEOUT s])
function(valvesph_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    VALVESPH_SHARED_DIR="${VALVESPH_SHARED_DIR}" VALVESPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VALVESPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir core segmentation particle_gen solver structure metrics reports pipelines integration
            validation bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
