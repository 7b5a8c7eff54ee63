# Tests of the learned stages' library (core/nn): blocks, models, checkpoints,
# the training loop. Built only with libtorch; labelled `nn` (ctest -L nn).
if(NOT TARGET gopla_nn)
  return()
endif()
set_property(DIRECTORY APPEND PROPERTY LABELS nn)

add_executable(gopla-test-nn test_blocks.cpp test_models.cpp test_checkpoints.cpp test_training.cpp
  test_hidden_bottom.cpp)
# The internal headers (core/nn/src) are what these tests exercise.
target_include_directories(gopla-test-nn PRIVATE ${PROJECT_SOURCE_DIR}/core/nn/src)
target_link_libraries(gopla-test-nn PRIVATE gopla::nn gopla::geometry ${TORCH_LIBRARIES} GTest::gtest_main)
target_compile_options(gopla-test-nn PRIVATE ${TORCH_CXX_FLAGS})
target_precompile_headers(gopla-test-nn PRIVATE <torch/torch.h>)
target_compile_definitions(gopla-test-nn PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_BINARY="$<TARGET_FILE:gopla>" GOPLA_TEST_DATA="${CMAKE_CURRENT_BINARY_DIR}/tiny")
add_dependencies(gopla-test-nn gopla)

# A tiny generated data set shared by the training tests (ctest fixture).
add_test(NAME nn.data COMMAND ${CMAKE_COMMAND} -E env --unset=GOPLA_PLUGIN_PATH
  $<TARGET_FILE:gopla> --quiet datagen --pipeline ${PROJECT_SOURCE_DIR}/pipelines/datagen/gopla.yaml
  --out ${CMAKE_CURRENT_BINARY_DIR}/tiny --samples 12 --seed 5 --jobs 2)
set_tests_properties(nn.data PROPERTIES FIXTURES_SETUP nn_data TIMEOUT 300)

# A few ctest entries, not one per test: starting the program (libtorch) costs more than most tests.
add_test(NAME nn.Blocks COMMAND gopla-test-nn --gtest_filter=Schedule.*:Neighbours.*:Categories.*:Features.*:Blocks.*:HiddenBottom.*)
add_test(NAME nn.Models COMMAND gopla-test-nn --gtest_filter=Mapper.*:InstructionMapper.*:Planner.*)
add_test(NAME nn.Checkpoints COMMAND gopla-test-nn --gtest_filter=Checkpoint.*)
add_test(NAME nn.Training COMMAND gopla-test-nn --gtest_filter=Training.*)
set_tests_properties(nn.Blocks nn.Models nn.Checkpoints PROPERTIES TIMEOUT 300)
set_tests_properties(nn.Training PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED nn_data)
