cmake_minimum_required(VERSION 3.25)
project(valvesph VERSION 0.1.0 DESCRIPTION "Meshless SPH heart-valve simulation pipeline"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-deprecated-declarations -Wno-missing-field-initializers)

include(cmake/SimdLevel.cmake)
include(cmake/Dependencies.cmake)
include(cmake/GitVersion.cmake)

enable_testing()
include(GoogleTest)

# One folder per stage; a stage not built yet is absent (its folder does not exist).
foreach(dir core segmentation particle_gen solver metrics reports pipelines)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(tests)
