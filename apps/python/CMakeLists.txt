# The Python package `gopla`: gopla/__init__.py (pure Python) and the pybind11
# module gopla/_gopla*.so, laid out as a package in build/python (importable
# with PYTHONPATH=build/python) and installed under
# PREFIX/lib/python3/dist-packages/gopla.
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter: pybind11, NumPy and pytest come as its packages (a
# pyenv or venv python3 first on PATH has none of them). -DPython3_EXECUTABLE=
# picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "gopla: pybind11 or Python 3 not found, building without the Python package")
  return()
endif()

set(GOPLA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/gopla)
set(GOPLA_INSTALL_PYTHON_DIR lib/python3/dist-packages/gopla CACHE PATH
  "where the Python package is installed, relative to the prefix")
pybind11_add_module(gopla_python MODULE src/module.cpp src/frame_arrays.cpp)
set_target_properties(gopla_python PROPERTIES OUTPUT_NAME _gopla
  LIBRARY_OUTPUT_DIRECTORY ${GOPLA_PYTHON_DIR})
target_link_libraries(gopla_python PRIVATE gopla::place gopla::geometry gopla::kernel nlohmann_json::nlohmann_json)
# Installed: the libraries from the package folder, wherever the prefix goes.
file(RELATIVE_PATH gopla_python_to_lib ${CMAKE_INSTALL_PREFIX}/${GOPLA_INSTALL_PYTHON_DIR}
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(gopla_python PROPERTIES INSTALL_RPATH "$ORIGIN/${gopla_python_to_lib}")

# The pure-Python half next to it (copied at build time, so edits show up on rebuild).
add_custom_command(TARGET gopla_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/gopla/__init__.py
          ${GOPLA_PYTHON_DIR}/__init__.py)

install(TARGETS gopla_python LIBRARY DESTINATION ${GOPLA_INSTALL_PYTHON_DIR})
install(FILES gopla/__init__.py DESTINATION ${GOPLA_INSTALL_PYTHON_DIR})
set(GOPLA_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(GOPLA_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
