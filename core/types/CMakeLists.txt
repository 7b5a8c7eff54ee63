find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(gopla_types SHARED
  src/relation.cpp
  src/request.cpp
  src/payload_json.cpp
  src/placement.cpp
  src/resting_height.cpp
  src/point_cloud.cpp
  src/mesh.cpp
  src/affordance_label.cpp
  src/rng.cpp)
add_library(gopla::types ALIAS gopla_types)
set_target_properties(gopla_types PROPERTIES EXPORT_NAME types
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_types PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gopla_types PUBLIC gopla::kernel Eigen3::Eigen PRIVATE yaml-cpp)

install(TARGETS gopla_types EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
