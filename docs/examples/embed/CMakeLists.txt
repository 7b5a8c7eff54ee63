# A program that embeds the gopla kernel, built against an installed gopla:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<gopla prefix>
#   cmake --build build
#   build/embed_example <scene.yaml> [PIPELINE.yaml] [--set STAGE.PARAM=VALUE]...
cmake_minimum_required(VERSION 3.20)
project(gopla_embed_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(gopla 0.1 REQUIRED)

add_executable(embed_example main.cpp)
# gopla::stages brings gopla::types and gopla::kernel with it.
target_link_libraries(embed_example PRIVATE gopla::stages)
# The plugin folder of the installed gopla (beside its libgopla_kernel.so), so
# that the bundled example plugins are found without GOPLA_PLUGIN_PATH.
target_compile_definitions(embed_example PRIVATE
  GOPLA_INSTALLED_PLUGIN_DIR="$<TARGET_FILE_DIR:gopla::kernel>/gopla/plugins")
