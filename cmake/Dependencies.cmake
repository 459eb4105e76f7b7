# Debian 12 packages only (scripts/install_deps.sh installs them).
find_package(OpenMP REQUIRED COMPONENTS CXX)
# CGAL ships a FindEigen3 module that shadows Eigen's own config: ask for the config.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# zlib: the HDF5 writer deflates chunks itself, on all threads (core/src/h5_deflate.hpp)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)

# VTK pulls in the MPI HDF5 and the hdf5.pc alternative then points at it: pin the serial one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5_SERIAL REQUIRED IMPORTED_TARGET hdf5-serial)

# Heavy geometry/imaging packages are found only where a stage uses them.
macro(valvesph_find_itk)
  if(NOT ITK_FOUND)
    # GDCM's CMake config complains about optional tools it does not need; keep it quiet.
    set(_vsph_msg_level ${CMAKE_MESSAGE_LOG_LEVEL})
    set(CMAKE_MESSAGE_LOG_LEVEL ERROR)
    find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONIFTI ITKIONRRD
                 ITKIOMeta ITKImageIntensity ITKThresholding ITKLabelMap ITKMathematicalMorphology
                 ITKImageFilterBase ITKDistanceMap ITKSmoothing ITKBinaryMathematicalMorphology)
    set(CMAKE_MESSAGE_LOG_LEVEL ${_vsph_msg_level})
    include(${ITK_USE_FILE})
  endif()
endmacro()

macro(valvesph_find_vtk)
  if(NOT VTK_FOUND)
    find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
                 FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
                 IOXML IOGeometry IOLegacy IOImage ImagingCore)
  endif()
endmacro()

macro(valvesph_find_cgal)
  if(NOT CGAL_FOUND)
    find_package(CGAL 5.5 REQUIRED)
  endif()
endmacro()
