configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(valvesph_core
  src/atomic.cpp src/case.cpp src/centreline.cpp src/config.cpp src/csv.cpp src/h5.cpp src/h5_deflate.cpp src/hash.cpp src/interrupt.cpp src/log.cpp
  src/manifest.cpp src/memory.cpp src/particles.cpp src/point_grid.cpp src/process.cpp src/results.cpp src/stage.cpp src/stress.cpp src/units.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(valvesph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_core
  PUBLIC nlohmann_json::nlohmann_json PkgConfig::HDF5_SERIAL OpenMP::OpenMP_CXX Eigen3::Eigen
  PRIVATE CLI11::CLI11 OpenSSL::Crypto ZLIB::ZLIB)
