cmake_minimum_required(VERSION 3.20)
project(gopla VERSION 0.1.0 DESCRIPTION "Language-guided, physically plausible object placement" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GOPLA_BUILD_TESTS "Build the test suite" ON)
option(GOPLA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GOPLA_BUILD_APPS "Build the gopla command and the bundled plugins" ON)
option(GOPLA_BUILD_GEOMETRY "Build the geometry layer (PCL, OpenCV, FCL, Embree, assimp, WordNet)" ON)
option(GOPLA_MPI "Build gopla datagen with OpenMPI: mpirun -np N gopla datagen ... shards by rank" ON)
set(GOPLA_WITH_TORCH AUTO CACHE STRING
  "Build the learned stages with libtorch (core/nn, perceiver mapper, diffusion planner, gopla train): ON, OFF or AUTO (when found)")
set_property(CACHE GOPLA_WITH_TORCH PROPERTY STRINGS AUTO ON OFF)
option(GOPLA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(GOPLA_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(GOPLA_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/gopla/plugins)
set(GOPLA_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/gopla/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if(GOPLA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every target warns alike; the libraries' own headers come in as SYSTEM
# (or from /usr/include) and stay quiet.
add_compile_options(-Wall -Wextra)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Boost 1.74 REQUIRED)

include(cmake/GoplaPlugin.cmake)
include(cmake/GoplaLibrary.cmake)

# libtorch for the learned stages, found here so that core/nn, the plugins and
# the tests all see its targets; without it everything else still builds.
set(GOPLA_HAVE_TORCH OFF)
if(GOPLA_BUILD_GEOMETRY AND NOT GOPLA_WITH_TORCH STREQUAL "OFF")
  find_package(Torch QUIET)
  if(Torch_FOUND)
    set(GOPLA_HAVE_TORCH ON)
  elseif(GOPLA_WITH_TORCH STREQUAL "ON")
    message(FATAL_ERROR "GOPLA_WITH_TORCH=ON but libtorch was not found (Debian: libtorch-dev)")
  else()
    message(STATUS "gopla: libtorch not found, building without the learned stages")
  endif()
endif()

if(GOPLA_BUILD_APPS AND NOT GOPLA_BUILD_GEOMETRY)
  message(FATAL_ERROR "GOPLA_BUILD_APPS needs GOPLA_BUILD_GEOMETRY (the gopla command reads scenes and meshes)")
endif()

# gopla's own data (gopla/kernel/install_paths.hpp): PREFIX/share/gopla once
# installed; in the build tree, links into the checkout (edits need no
# rebuild), plus `shared-data` to the reference data when it is there.
set(GOPLA_DATA_FOLDERS pipelines data models schemas)
set(GOPLA_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "the shared reference data")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/gopla)
foreach(folder ${GOPLA_DATA_FOLDERS})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${PROJECT_BINARY_DIR}/share/gopla/${folder} SYMBOLIC)
endforeach()
if(IS_DIRECTORY "${GOPLA_SHARED_DATA}")
  file(CREATE_LINK ${GOPLA_SHARED_DATA} ${PROJECT_BINARY_DIR}/share/gopla/shared-data SYMBOLIC)
endif()
install(DIRECTORY ${GOPLA_DATA_FOLDERS} DESTINATION ${CMAKE_INSTALL_DATADIR}/gopla)

add_subdirectory(core)
if(GOPLA_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(plugins)
  add_subdirectory(apps)
  # The command and its bundled plugins, without the tests and benchmarks:
  # what `make demo` needs on a fresh machine.
  get_property(gopla_plugin_targets GLOBAL PROPERTY GOPLA_PLUGIN_TARGETS)
  add_custom_target(gopla_app DEPENDS gopla ${gopla_plugin_targets})
  # The Python package (pybind11), when pybind11 and Python 3 are there.
  add_subdirectory(apps/python)
endif()

if(GOPLA_BUILD_TESTS OR GOPLA_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installed CMake package: find_package(gopla) + gopla_add_plugin out of tree.
include(CMakePackageConfigHelpers)
install(EXPORT goplaTargets NAMESPACE gopla:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gopla)
configure_package_config_file(cmake/goplaConfig.cmake.in ${PROJECT_BINARY_DIR}/goplaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gopla)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/goplaConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/goplaConfig.cmake ${PROJECT_BINARY_DIR}/goplaConfigVersion.cmake
  cmake/GoplaPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gopla)
# pkg-config beside the CMake package (kernel, types, stages): `pkg-config --cflags --libs gopla`.
file(RELATIVE_PATH GOPLA_PC_INCLUDE_FROM_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_INCLUDEDIR})
configure_file(cmake/gopla.pc.in ${PROJECT_BINARY_DIR}/gopla.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/gopla.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
