# libFuzzer targets (GOPLA_FUZZ=ON, clang++), each run bounded by a ctest test
# and each with a self-test that proves a crash fails its test:
#   gopla-fuzz-pipeline      pipeline YAML + --set overrides, validated
#   gopla-fuzz-pcd           a PCD file as a scene and as a cloud
#   gopla-fuzz-scene-dir     a scene directory (camera.yaml, PNGs, objects.yaml)
#   gopla-fuzz-mesh          OBJ / PLY / STL through assimp
#   gopla-fuzz-request       a request YAML file
#   gopla-fuzz-arrange-plan  an arrangement plan YAML file
#   gopla-fuzz-llm-reply     a language model's reply to the openai translator
# `make fuzz` runs them longer (GOPLA_FUZZ_SECONDS).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "GOPLA_FUZZ needs clang++ (libFuzzer): tests/fuzz is skipped")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
# Coverage feedback from the code under test, not only from the harness. The
# sanitizer runtime, linked into every executable of a GOPLA_SANITIZE build,
# supplies the coverage callbacks to the other programs.
set(coverage_flags -fsanitize=fuzzer-no-link)

function(gopla_fuzz_target name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
endfunction()

gopla_fuzz_target(gopla-fuzz-pipeline fuzz_pipeline.cpp gopla::stages)
target_include_directories(gopla-fuzz-pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins/fixture)
if(GOPLA_SANITIZE)
  target_compile_options(gopla_kernel PRIVATE ${coverage_flags})
  target_compile_options(gopla_types PRIVATE ${coverage_flags})
endif()

# The readers' own sources, compiled here: the sanitizer build leaves the
# geometry layer (and its rendering, TSDF, collision) out.
find_package(MPI COMPONENTS C REQUIRED)  # Debian's PCL config needs it first
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(assimp REQUIRED)
set(geometry ${PROJECT_SOURCE_DIR}/core/geometry)
add_library(gopla_fuzz_readers STATIC
  ${geometry}/src/scene/cloud_io.cpp ${geometry}/src/scene/cloud_pcl2.cpp ${geometry}/src/scene/pcd_header.cpp
  ${geometry}/src/scene/scene_pcd.cpp ${geometry}/src/scene/scene_directory.cpp ${geometry}/src/scene/scene_objects.cpp
  ${geometry}/src/scene/camera_file.cpp ${geometry}/src/scene/image_headers.cpp ${geometry}/src/scene/image_undistortion.cpp
  ${geometry}/src/scene/npy_file.cpp ${geometry}/src/scene/scene_yaml.cpp
  ${geometry}/src/mesh/mesh_io.cpp ${geometry}/src/mesh/mesh_header.cpp
  ${PROJECT_SOURCE_DIR}/core/place/src/arrange_plan.cpp
  ${PROJECT_SOURCE_DIR}/plugins/translator/openai/reply.cpp)
target_include_directories(gopla_fuzz_readers PUBLIC ${geometry}/include ${geometry}/src
  ${PROJECT_SOURCE_DIR}/core/place/include ${PROJECT_SOURCE_DIR}/plugins/translator/openai)
target_include_directories(gopla_fuzz_readers SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(gopla_fuzz_readers PRIVATE ${PCL_DEFINITIONS})
target_compile_options(gopla_fuzz_readers PRIVATE ${coverage_flags})
target_link_libraries(gopla_fuzz_readers PUBLIC gopla::types gopla::kernel yaml-cpp nlohmann_json::nlohmann_json
  ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES} opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
  assimp::assimp)

gopla_fuzz_target(gopla-fuzz-pcd fuzz_pcd.cpp gopla_fuzz_readers)
gopla_fuzz_target(gopla-fuzz-scene-dir fuzz_scene_dir.cpp gopla_fuzz_readers)
gopla_fuzz_target(gopla-fuzz-mesh fuzz_mesh.cpp gopla_fuzz_readers)
gopla_fuzz_target(gopla-fuzz-request fuzz_request.cpp gopla_fuzz_readers)
gopla_fuzz_target(gopla-fuzz-arrange-plan fuzz_arrange_plan.cpp gopla_fuzz_readers)
gopla_fuzz_target(gopla-fuzz-llm-reply fuzz_llm_reply.cpp gopla_fuzz_readers)

# A short run in `make test` (the seeds, the regressions, a few thousand
# mutations); `make fuzz` runs each target for minutes.
set(GOPLA_FUZZ_SECONDS 30 CACHE STRING "How long fuzz_pipeline_yaml fuzzes (the readers: a third of it)")
math(EXPR reader_seconds "${GOPLA_FUZZ_SECONDS} / 3")

# gopla_fuzz_test(TEST TARGET SEEDS SECONDS [-DVAR=VALUE ...]): a bounded run
# of TARGET from the seed folder SEEDS (run_fuzz.cmake), and TEST_self_test:
# the same target on the self-test marker must fail with a reproducer.
function(gopla_fuzz_test name target seeds seconds)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSEEDS=${seeds} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name} -DMAX_TOTAL_TIME=${seconds} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  add_test(NAME ${name}_self_test
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/self_test -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}_self_test
            -DMAX_TOTAL_TIME=5 -DEXPECT_CRASH=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(${name}_self_test PROPERTIES LABELS fuzz TIMEOUT 120
    ENVIRONMENT GOPLA_FUZZ_SELF_TEST=1)
endfunction()

set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
gopla_fuzz_test(fuzz_pipeline_yaml gopla-fuzz-pipeline ${corpus}/pipeline ${GOPLA_FUZZ_SECONDS}
  -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/pipeline.dict -DSEED_GLOB=pipelines/*.yaml)
gopla_fuzz_test(fuzz_pcd gopla-fuzz-pcd ${corpus}/pcd ${reader_seconds}
  -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/pcd.dict)
gopla_fuzz_test(fuzz_scene_dir gopla-fuzz-scene-dir ${corpus}/scene_dir ${reader_seconds})
gopla_fuzz_test(fuzz_mesh gopla-fuzz-mesh ${corpus}/mesh ${reader_seconds}
  -DLEAK_SUPPRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/assimp.supp)
gopla_fuzz_test(fuzz_request gopla-fuzz-request ${corpus}/request ${reader_seconds}
  -DSEED_GLOB=data/demo/request.yaml)
gopla_fuzz_test(fuzz_arrange_plan gopla-fuzz-arrange-plan ${corpus}/arrange_plan ${reader_seconds}
  -DSEED_GLOB=data/demo/arrange-*.yaml)
gopla_fuzz_test(fuzz_llm_reply gopla-fuzz-llm-reply ${corpus}/llm_reply ${reader_seconds})
