find_package(benchmark REQUIRED)

add_executable(gopla-bench-kernel bench_kernel.cpp)
target_link_libraries(gopla-bench-kernel PRIVATE gopla::kernel benchmark::benchmark)
# Smoke run only (does it work at all?); figures come from `make bench`.
add_test(NAME bench_kernel_smoke COMMAND gopla-bench-kernel --benchmark_min_time=0.01)
set_tests_properties(bench_kernel_smoke PROPERTIES LABELS bench)

# Geometry benchmarks: one file per area (bench_geometry_*.cpp), one program.
if(GOPLA_BUILD_GEOMETRY)
  file(GLOB GOPLA_BENCH_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_geometry_*.cpp)
  if(GOPLA_BENCH_GEOMETRY_SOURCES)
    add_executable(gopla-bench-geometry ${GOPLA_BENCH_GEOMETRY_SOURCES})
    target_link_libraries(gopla-bench-geometry PRIVATE gopla::geometry benchmark::benchmark_main)
    target_compile_definitions(gopla-bench-geometry PRIVATE GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
    add_test(NAME bench_geometry_smoke COMMAND gopla-bench-geometry --benchmark_min_time=0.01)
    set_tests_properties(bench_geometry_smoke PROPERTIES LABELS bench)
  endif()
endif()

# The whole offline placement pipeline (plugins loaded from the build tree).
if(GOPLA_BUILD_APPS)
  add_executable(gopla-bench-place bench_place.cpp)
  target_link_libraries(gopla-bench-place PRIVATE gopla::place gopla::geometry benchmark::benchmark)
  target_compile_definitions(gopla-bench-place PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
  add_test(NAME bench_place_smoke COMMAND gopla-bench-place --benchmark_min_time=0.01
           --benchmark_filter=BM_PlaceOffline/)
  set_tests_properties(bench_place_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()

# Data generation end to end: samples per second and peak memory (issue 4's target).
if(GOPLA_BUILD_APPS)
  add_executable(gopla-bench-datagen bench_datagen.cpp)
  target_link_libraries(gopla-bench-datagen PRIVATE gopla::datagen benchmark::benchmark)
  target_compile_definitions(gopla-bench-datagen PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(gopla-bench-datagen gopla_plugin_demonstrations gopla_plugin_genetic gopla_plugin_assets
    gopla_plugin_refine_collisions gopla_plugin_orbit_camera gopla_plugin_placement_labels)
  add_test(NAME bench_datagen_smoke COMMAND gopla-bench-datagen --benchmark_filter=BM_Datagen/1
           --benchmark_min_time=0.01)
  set_tests_properties(bench_datagen_smoke PROPERTIES LABELS bench TIMEOUT 300)
endif()

# The benchmark's judges (core/evaluation): ground truth and one verdict, synthetic and real.
if(GOPLA_BUILD_APPS)
  add_executable(gopla-bench-evaluation bench_evaluation.cpp)
  target_link_libraries(gopla-bench-evaluation PRIVATE gopla::evaluation benchmark::benchmark)
  target_compile_definitions(gopla-bench-evaluation PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
  add_test(NAME bench_evaluation_smoke COMMAND gopla-bench-evaluation --benchmark_min_time=0.01)
  set_tests_properties(bench_evaluation_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()

# The learned stages (core/nn, libtorch): inference and training steps.
if(TARGET gopla_nn)
  add_executable(gopla-bench-nn bench_nn.cpp)
  target_include_directories(gopla-bench-nn PRIVATE ${PROJECT_SOURCE_DIR}/core/nn/src)
  target_link_libraries(gopla-bench-nn PRIVATE gopla::nn ${TORCH_LIBRARIES} benchmark::benchmark)
  target_compile_options(gopla-bench-nn PRIVATE ${TORCH_CXX_FLAGS})
  add_test(NAME bench_nn_smoke COMMAND gopla-bench-nn --benchmark_min_time=0.01)
  set_tests_properties(bench_nn_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
