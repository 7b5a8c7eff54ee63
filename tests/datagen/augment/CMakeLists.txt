# The data generator's scene-graph augmentation: scene graphs (eqs. 5-6),
# crossover, mutation and the Rng, on hand-made and random layouts.
# One program; ctest names: datagen.augment.<Suite>.<Test>.
file(GLOB GOPLA_AUGMENT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-datagen-augment ${GOPLA_AUGMENT_TEST_SOURCES})
target_link_libraries(gopla-test-datagen-augment PRIVATE gopla::datagen GTest::gtest_main)
set_property(DIRECTORY APPEND PROPERTY LABELS datagen)
gtest_discover_tests(gopla-test-datagen-augment TEST_PREFIX "datagen.augment." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS datagen TIMEOUT 60)
