gopla_add_library(kernel SOURCES
  src/error.cpp
  src/input_limits.cpp
  src/install_paths.cpp
  src/param.cpp
  src/payload.cpp
  src/descriptor.cpp
  src/stage.cpp
  src/registry.cpp
  src/plugin_loader.cpp
  src/pipeline_spec.cpp
  src/pipeline_extends.cpp
  src/pipeline_overrides.cpp
  src/resolve.cpp
  src/resolve_nested.cpp
  src/param_conversion.cpp
  src/suggestions.cpp
  src/pipeline.cpp
  src/schema.cpp
  src/stage_runner.cpp)
# Boost.DLL on std::filesystem: no Boost.Filesystem library to link.
target_compile_definitions(gopla_kernel PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE GOPLA_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# Plugins and programs built against the kernel need C++20 too (installed package included).
target_compile_features(gopla_kernel PUBLIC cxx_std_20)
target_link_libraries(gopla_kernel
  PUBLIC nlohmann_json::nlohmann_json Boost::headers
  PRIVATE yaml-cpp spdlog::spdlog ${CMAKE_DL_LIBS})
