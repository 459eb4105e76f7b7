# valvesph_structure: total-Lagrangian SPH leaflets, contact, chordae, mitral loading.
add_library(valvesph_structure
  src/neo_hookean.cpp src/solid_body.cpp src/tlsph_reference.cpp
  src/tlsph_deformation.cpp src/tlsph_stress_force.cpp
  src/hourglass_ganzenmueller.cpp src/surface_normals.cpp src/contact_wang.cpp
  src/chordae_springs.cpp src/pressure_load.cpp src/solid_stepper.cpp src/waveforms.cpp
  src/mitral_model.cpp src/mitral_store.cpp src/scenario.cpp src/layer_face_area.cpp
  src/leaflet_columns.cpp)
target_include_directories(valvesph_structure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_structure PUBLIC valvesph_solver valvesph_core Eigen3::Eigen
                      OpenMP::OpenMP_CXX)
target_compile_options(valvesph_structure PRIVATE $<$<CONFIG:Release>:-O3>)
