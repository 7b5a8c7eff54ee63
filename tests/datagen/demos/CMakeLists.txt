# The human demonstration scenes of the data generator (data/demos/): every
# file against schemas/demo.schema.json, read as a layout, its categories,
# footprints, sizes and rendered view checked; data/demos/index.yaml; and the
# deliberately broken fixtures of bad/ each rejected with a clear message.
# The files are listed when the tests are discovered (DISCOVERY_MODE PRE_TEST):
# a new demo gets its own tests without a rebuild.
# ctest names: datagen.demos.<Suite>.<Test>.
add_executable(gopla-test-datagen-demos test_demos.cpp)
target_link_libraries(gopla-test-datagen-demos PRIVATE gopla::geometry GTest::gtest_main nlohmann_json::nlohmann_json
  yaml-cpp)
target_include_directories(gopla-test-datagen-demos PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(gopla-test-datagen-demos PRIVATE
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_DEMO_BAD_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad")
gtest_discover_tests(gopla-test-datagen-demos TEST_PREFIX "datagen.demos." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS datagen TIMEOUT 120)
