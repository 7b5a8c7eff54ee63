# Ground-truth labels of generated samples (core/datagen/labels.hpp): the
# dropped object, its plans, subsets, affordance labels, poses, clouds and
# instructions on hand-made layouts and on every demo of data/demos.
# ctest names: datagen.labels.<Suite>.<Test>.
file(GLOB GOPLA_LABELS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-datagen-labels ${GOPLA_LABELS_TEST_SOURCES})
target_link_libraries(gopla-test-datagen-labels PRIVATE gopla::datagen GTest::gtest_main)
target_compile_definitions(gopla-test-datagen-labels PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_property(DIRECTORY APPEND PROPERTY LABELS datagen)
gtest_discover_tests(gopla-test-datagen-labels TEST_PREFIX "datagen.labels." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS datagen TIMEOUT 120)
