# A program that places objects through gopla's embedding API (gopla::Placer),
# built against an installed gopla:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<gopla prefix>
#   cmake --build build
#   build/place_example PIPELINE.yaml SCENE OBJECT "INSTRUCTION"
cmake_minimum_required(VERSION 3.20)
project(gopla_place_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(gopla 0.1 REQUIRED)

add_executable(place_example main.cpp)
target_link_libraries(place_example PRIVATE gopla::place)
# The bundled plugins of the installed gopla (beside its libraries), so that no
# GOPLA_PLUGIN_PATH is needed.
target_compile_definitions(place_example PRIVATE
  GOPLA_INSTALLED_PLUGIN_DIR="$<TARGET_FILE_DIR:gopla::kernel>/gopla/plugins")
