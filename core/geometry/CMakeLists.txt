# The geometry layer: scenes, clouds, planes, footprints, TSDF, collision,
# meshes, rendering, categories. Heavy libraries (PCL, OpenCV, FCL, Embree,
# assimp, WordNet) are PRIVATE: the public headers use only Eigen and gopla types.
# One source file per concern; new files in src/ are picked up automatically.

# Debian 12's PCL pulls VTK targets that reference MPI::MPI_C: find MPI first
# (FindMPI needs the C language enabled, hence LANGUAGES C CXX at the top).
find_package(MPI COMPONENTS C REQUIRED)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search filters sample_consensus segmentation features surface)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(fcl REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)

# Sources grouped like the tests: categories/ (the category table, WordNet),
# mesh/ (meshes, the procedural library, rendering, depth noise, colours),
# scene/ (frames, clouds, layouts, the support, footprints, descriptors),
# volume/ (TSDF and collision).
file(GLOB GOPLA_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
# libpng directly for the scene writer (src/scene/png_writer.hpp: twice as fast as cv::imwrite).
find_package(PNG REQUIRED)
gopla_add_library(geometry SOURCES ${GOPLA_GEOMETRY_SOURCES})
target_include_directories(gopla_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(gopla_geometry SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${WORDNET_INCLUDE_DIR})
target_compile_definitions(gopla_geometry PRIVATE ${PCL_DEFINITIONS}
  GOPLA_WORDNET_DICT="/usr/share/wordnet")
target_link_libraries(gopla_geometry
  PUBLIC gopla::types
  PRIVATE ${PCL_LIBRARIES} opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d PNG::PNG fcl embree assimp::assimp
          ${WORDNET_LIBRARY} yaml-cpp)
