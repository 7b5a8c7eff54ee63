find_package(benchmark REQUIRED)

add_executable(gopla-bench-kernel bench_kernel.cpp)
target_link_libraries(gopla-bench-kernel PRIVATE gopla::kernel benchmark::benchmark)
# Smoke run only (does it work at all?); figures come from `make bench`.
add_test(NAME bench_kernel_smoke COMMAND gopla-bench-kernel --benchmark_min_time=0.01)
set_tests_properties(bench_kernel_smoke PROPERTIES LABELS bench)
