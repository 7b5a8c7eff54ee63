find_package(Eigen3 3.3 REQUIRED NO_MODULE)

gopla_add_library(types SOURCES
  src/relation.cpp
  src/request.cpp
  src/payload_json.cpp
  src/placement.cpp
  src/resting_height.cpp
  src/point_cloud.cpp
  src/mesh.cpp
  src/affordance_label.cpp
  src/rng.cpp)
target_link_libraries(gopla_types PUBLIC gopla::kernel Eigen3::Eigen PRIVATE yaml-cpp)
