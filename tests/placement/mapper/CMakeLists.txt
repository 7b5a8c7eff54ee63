# The mapper relation_field run alone through the single-stage runner, and the
# affordance maps of core/placement (label, targets, fine and coarse
# composition) called directly. ctest names: placement.mapper.<Suite>.<Test>.
#
# This folder also builds the fixture the cost and planner tests share
# (stage_fixture.hpp: plugins loaded from the build, rendered layouts detected
# by gt_instances, stages run alone, cost terms made by their factory).
add_library(gopla-test-placement-stage-fixture STATIC stage_fixture.cpp)
target_include_directories(gopla-test-placement-stage-fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gopla-test-placement-stage-fixture PUBLIC gopla::placement gopla::geometry gopla::kernel
  gopla::stages GTest::gtest)
target_compile_definitions(gopla-test-placement-stage-fixture PUBLIC
  GOPLA_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/gopla/plugins"
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Every placement plugin the three programs load.
add_dependencies(gopla-test-placement-stage-fixture gopla_plugin_gt_instances gopla_plugin_relation_field
  gopla_plugin_sampling gopla_plugin_affordance_sampler gopla_plugin_affordance gopla_plugin_tsdf_collision
  gopla_plugin_support gopla_plugin_workspace)

file(GLOB GOPLA_MAPPER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-placement-mapper ${GOPLA_MAPPER_TEST_SOURCES})
target_link_libraries(gopla-test-placement-mapper PRIVATE gopla-test-placement-stage-fixture GTest::gtest_main)
# Labels as a directory property: CMake 3.25's gtest_discover_tests splits a
# list given in PROPERTIES ("LABELS placement;mapper" makes `mapper` a property name).
set_property(DIRECTORY APPEND PROPERTY LABELS placement mapper)
gtest_discover_tests(gopla-test-placement-mapper TEST_PREFIX "placement.mapper." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120)
