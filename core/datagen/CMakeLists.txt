# The data generator's scene-graph augmentation (paper §III-C): scene graphs
# of layouts (eqs. 5-6), crossover of category-matched subtrees, mutation by
# functional similarity, and the explicit-seed Rng they draw from.
# New files in src/ are picked up automatically.
file(GLOB GOPLA_DATAGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
gopla_add_library(datagen SOURCES ${GOPLA_DATAGEN_SOURCES})
# NLopt: the collision refinement's gradient steps (refinement.cpp).
find_package(NLopt REQUIRED)
target_link_libraries(gopla_datagen PUBLIC gopla::geometry PRIVATE NLopt::nlopt)
# default_demo_index(): the demonstrations of the source tree.
