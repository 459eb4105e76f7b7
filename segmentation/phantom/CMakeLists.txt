add_library(valvesph_phantom src/label_volume.cpp src/mitral_phantom.cpp src/aorta_phantom.cpp
                             src/nifti_io.cpp
                             src/write_phantom.cpp)
target_include_directories(valvesph_phantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_phantom PUBLIC valvesph_core Eigen3::Eigen PRIVATE ${ITK_LIBRARIES})

add_executable(valvesph-phantom src/phantom_main.cpp)
target_link_libraries(valvesph-phantom PRIVATE valvesph_phantom CLI11::CLI11)
