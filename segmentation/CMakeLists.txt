valvesph_find_itk()
add_subdirectory(phantom)
valvesph_find_vtk()
find_package(ZLIB REQUIRED)

# ITK and VTK each live in one translation unit (label_io_itk.cpp, vtk_io.cpp) to keep the
# build cheap; everything else is Eigen.
add_library(valvesph_segmentation
  src/label_io_itk.cpp src/vtk_io.cpp
  src/image_header.cpp src/image_header_nifti.cpp src/image_header_nrrd.cpp
  src/image_header_meta.cpp src/image_header_check.cpp
  src/label_grid.cpp src/mesh.cpp src/curve.cpp src/leaflet_surface.cpp src/mitral.cpp
  src/mitral_quality.cpp
  src/papillary.cpp src/aorta.cpp src/caps.cpp src/inputs.cpp src/segment_stage.cpp
  src/segment_aorta.cpp src/lumen_regions.cpp src/leaflet_voxels.cpp src/junctions.cpp
  src/plausibility.cpp src/model_faces.cpp src/branch_ends.cpp src/centreline.cpp)
target_include_directories(valvesph_segmentation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(valvesph_segmentation
  PUBLIC valvesph_core valvesph_phantom Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE ${ITK_LIBRARIES} ${VTK_LIBRARIES} ZLIB::ZLIB)

add_executable(valvesph-segment src/segment_main.cpp)
target_link_libraries(valvesph-segment PRIVATE valvesph_segmentation)
