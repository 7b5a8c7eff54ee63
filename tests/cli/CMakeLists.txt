# Tests of the gopla command as a user runs it, and of the checked-in
# pipelines and schema. They run the built binary; nothing is mocked.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(test_cli PRIVATE
  GOPLA_BIN="$<TARGET_FILE:gopla>"
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_NOT_A_PLUGIN="$<TARGET_FILE:gopla_types>"
  GOPLA_WITH_LEARNED=$<BOOL:${GOPLA_HAVE_TORCH}>)
add_dependencies(test_cli gopla gopla_plugin_examples)
gtest_discover_tests(test_cli PROPERTIES LABELS cli)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)

# gopla train (libtorch builds only): bad input, the loss plot (training_plot.cpp and text_drawing.cpp
# compiled in), and tiny trainings on a data set the suite makes once. Two
# ctest entries, not one per test, so that data set is generated once.
if(TARGET gopla_nn)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_executable(test_train_cli test_train_cli.cpp ${PROJECT_SOURCE_DIR}/apps/gopla/training_plot.cpp
    ${PROJECT_SOURCE_DIR}/apps/gopla/text_drawing.cpp)
  target_include_directories(test_train_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common
    ${PROJECT_SOURCE_DIR}/apps/gopla)
  target_link_libraries(test_train_cli PRIVATE GTest::gtest_main gopla::nn gopla::kernel
    opencv_core opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(test_train_cli PRIVATE
    GOPLA_BIN="$<TARGET_FILE:gopla>"
    GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_train_cli gopla gopla_plugin_demonstrations gopla_plugin_assets
    gopla_plugin_refine_collisions gopla_plugin_orbit_camera gopla_plugin_placement_labels)
  add_test(NAME cli.train.Command COMMAND test_train_cli --gtest_filter=TrainCli.*:TrainingPlot.*)
  add_test(NAME cli.train.EndToEnd COMMAND test_train_cli --gtest_filter=TrainEndToEnd.*)
  set_tests_properties(cli.train.Command PROPERTIES LABELS cli TIMEOUT 60)
  set_tests_properties(cli.train.EndToEnd PROPERTIES LABELS "cli;nn" TIMEOUT 600)
endif()
