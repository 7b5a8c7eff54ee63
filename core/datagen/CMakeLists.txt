# The data generator's scene-graph augmentation (paper §III-C): scene graphs
# of layouts (eqs. 5-6), crossover of category-matched subtrees, mutation by
# functional similarity, and the explicit-seed Rng they draw from.
# New files in src/ are picked up automatically.
file(GLOB GOPLA_DATAGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_datagen SHARED ${GOPLA_DATAGEN_SOURCES})
add_library(gopla::datagen ALIAS gopla_datagen)
set_target_properties(gopla_datagen PROPERTIES EXPORT_NAME datagen
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_datagen PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# NLopt: the collision refinement's gradient steps (refinement.cpp).
find_package(NLopt REQUIRED)
target_link_libraries(gopla_datagen PUBLIC gopla::geometry PRIVATE NLopt::nlopt)
# default_demo_index(): the demonstrations of the source tree.

install(TARGETS gopla_datagen EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
