add_library(gopla_stages SHARED
  src/kinds.cpp
  src/cost_batch.cpp
  src/cost_set.cpp)
add_library(gopla::stages ALIAS gopla_stages)
set_target_properties(gopla_stages PROPERTIES EXPORT_NAME stages
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_stages PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gopla_stages PUBLIC gopla::kernel gopla::types)

install(TARGETS gopla_stages EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
