# Leaflet mechanics tests. The library is normally added by solver/CMakeLists.txt; before the
# solver engine exists it is added from here so these tests still build.
if(NOT TARGET valvesph_structure)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../solver/structure
                   ${CMAKE_BINARY_DIR}/solver/structure)
endif()

valvesph_add_test(NAME test_structure LABEL unit
  SOURCES test_neo_hookean.cpp test_point_grid.cpp test_tlsph.cpp
  LIBS valvesph_structure)
