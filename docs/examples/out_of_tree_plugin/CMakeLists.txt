# A third-party gopla plugin, built against an installed gopla:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<gopla prefix>
#   cmake --build build
#   export GOPLA_PLUGIN_PATH=$PWD/build/plugins
#   <gopla prefix>/bin/gopla plugins --kind translator
cmake_minimum_required(VERSION 3.20)
project(handedness_plugins VERSION 1.0.0 LANGUAGES CXX)

# gopla's headers are C++20 and the loader refuses plugins built as older C++.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Brings the imported targets gopla::kernel, gopla::types, gopla::stages and
# the function gopla_add_plugin().
find_package(gopla 0.1 REQUIRED)
message(STATUS "Building against gopla ${gopla_VERSION} from ${gopla_DIR}")

# Makes the MODULE library build/plugins/handedness.so (target gopla_plugin_handedness).
gopla_add_plugin(handedness SOURCES handedness_plugins.cpp)

# gopla_add_plugin installs nothing outside the gopla tree; install the library
# wherever GOPLA_PLUGIN_PATH will point.
include(GNUInstallDirs)
install(TARGETS gopla_plugin_handedness LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gopla/plugins)
