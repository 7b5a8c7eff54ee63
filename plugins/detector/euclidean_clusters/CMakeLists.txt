# euclidean_clusters.so: objects of an unlabelled RGB-D scene as Euclidean
# clusters or convex segments (supervoxels + LCCP) above the support plane
# (PCL). PCL stays inside this plugin.
find_package(MPI COMPONENTS C REQUIRED)  # Debian's PCL/VTK targets reference MPI::MPI_C
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search filters segmentation)
gopla_add_plugin(euclidean_clusters SOURCES euclidean_clusters.cpp clustering.cpp convexity.cpp hints.cpp
  LIBS gopla::detector_common gopla::geometry ${PCL_LIBRARIES} yaml-cpp)
target_include_directories(gopla_plugin_euclidean_clusters SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(gopla_plugin_euclidean_clusters PRIVATE ${PCL_DEFINITIONS})
target_compile_options(gopla_plugin_euclidean_clusters PRIVATE -Wall -Wextra)
