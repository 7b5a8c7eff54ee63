# euclidean_clusters.so: objects of an unlabelled RGB-D scene as Euclidean
# clusters or convex segments (supervoxels + LCCP) above the support plane
# (PCL), named by the category recogniser of core/nn when the build has
# libtorch. PCL stays inside this plugin.
find_package(MPI COMPONENTS C REQUIRED)  # Debian's PCL/VTK targets reference MPI::MPI_C
find_package(PCL 1.12 REQUIRED COMPONENTS common kdtree search filters segmentation)
set(GOPLA_CLUSTERS_LIBS gopla::detector_common gopla::geometry gopla::placement ${PCL_LIBRARIES} yaml-cpp)
if(TARGET gopla_nn)
  list(APPEND GOPLA_CLUSTERS_LIBS gopla::nn)
endif()
gopla_add_plugin(euclidean_clusters
  SOURCES plugin.cpp clustering.cpp convexity.cpp hints.cpp recognition.cpp
  LIBS ${GOPLA_CLUSTERS_LIBS})
target_include_directories(gopla_plugin_euclidean_clusters SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(gopla_plugin_euclidean_clusters PRIVATE ${PCL_DEFINITIONS})
if(TARGET gopla_nn)
  target_compile_definitions(gopla_plugin_euclidean_clusters PRIVATE GOPLA_WITH_RECOGNISER)
endif()
