# Scenes, point clouds, support plane, footprints: analytic answers and the
# real mOSD frames (skipped with a message where GOPLA_SHARED_DATA is absent).
# One program; ctest names: geometry.scene.<Suite>.<Test>.
# OpenCV to write the deliberately broken images of the bad-input tests, and
# (calib3d) the distorted pixels the undistortion test expects.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs calib3d)
file(GLOB GOPLA_SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-geometry-scene ${GOPLA_SCENE_TEST_SOURCES})
target_link_libraries(gopla-test-geometry-scene PRIVATE gopla::geometry opencv_core opencv_imgcodecs opencv_calib3d
  GTest::gtest_main)
target_compile_definitions(gopla-test-geometry-scene PRIVATE GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
gtest_discover_tests(gopla-test-geometry-scene TEST_PREFIX "geometry.scene." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS geometry TIMEOUT 120)

# The command line on a real frame, where the gopla command is built.
if(TARGET gopla)
  add_test(NAME geometry.scene.cli.info_and_export
    COMMAND ${CMAKE_COMMAND} -DGOPLA=$<TARGET_FILE:gopla> -DSCENE=${GOPLA_SHARED_DATA}/real/mosd/test50.pcd
            -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_command.cmake)
  set_tests_properties(geometry.scene.cli.info_and_export PROPERTIES LABELS "geometry;cli"
    SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 120)
endif()
