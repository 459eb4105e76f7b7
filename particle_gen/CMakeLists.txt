# Particle generation stage: segmentation structures -> particle bodies (particles.h5).
# CGAL is confined to src/geometry.cpp (compile cost). Surfaces are read with the
# segmentation library's reader (the stage that writes them), meshes are its TriMesh.
valvesph_find_cgal()

add_library(valvesph_particle_gen
  src/geometry.cpp src/inputs.cpp src/schema.cpp src/cell_list.cpp
  src/surface_sampler.cpp src/leaflets.cpp src/chordae.cpp src/lumen.cpp src/wall_layers.cpp
  src/lumen_caps.cpp src/sewing_cuff.cpp src/memory_estimate.cpp
  src/mechanical_valve.cpp src/native_aortic.cpp src/diagnostics.cpp src/particles_stage.cpp)
target_include_directories(valvesph_particle_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_particle_gen
  PUBLIC valvesph_core valvesph_segmentation Eigen3::Eigen PRIVATE CGAL::CGAL)
set_source_files_properties(src/geometry.cpp PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")

add_executable(valvesph-particles src/particles_main.cpp)
target_link_libraries(valvesph-particles PRIVATE valvesph_particle_gen)
