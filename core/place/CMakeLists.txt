# The placement API for embedding programs: Placer / place(request) -> result.
add_library(gopla_place SHARED src/placer.cpp src/arrange.cpp src/arrange_plan.cpp)
add_library(gopla::place ALIAS gopla_place)
set_target_properties(gopla_place PROPERTIES EXPORT_NAME place
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_place PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gopla_place PUBLIC gopla::kernel gopla::types PRIVATE gopla::geometry nlohmann_json::nlohmann_json yaml-cpp)

install(TARGETS gopla_place EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
