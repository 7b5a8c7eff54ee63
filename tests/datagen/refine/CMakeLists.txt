# Collision refinement of generated scenes (core/datagen refinement.hpp):
# overlapping boxes separated with little motion, untouched layouts, trapped
# objects dropped, the support kept, stacks moved as one, determinism, and
# seeded crossover/mutation outputs of data/demos ending collision-free by an
# independent FCL check. ctest names: datagen.refine.<Suite>.<Test>.
add_executable(gopla-test-datagen-refine test_refinement.cpp)
target_link_libraries(gopla-test-datagen-refine PRIVATE gopla::datagen GTest::gtest_main)
target_compile_definitions(gopla-test-datagen-refine PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_property(DIRECTORY APPEND PROPERTY LABELS datagen)
gtest_discover_tests(gopla-test-datagen-refine TEST_PREFIX "datagen.refine." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS datagen TIMEOUT 120)
