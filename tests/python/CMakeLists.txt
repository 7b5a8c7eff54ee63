# The Python package through pytest (Debian python3-pytest), one ctest per
# file so that they run in parallel; the package from build/python, the
# plugins and data from the build tree beside it.
if(NOT TARGET gopla_python)
  return()
endif()
execute_process(COMMAND ${GOPLA_PYTHON_EXECUTABLE} -c "import pytest, numpy"
  RESULT_VARIABLE gopla_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(gopla_pytest_missing)
  message(WARNING "gopla: python3-pytest or python3-numpy missing; the Python tests are not registered "
                  "(scripts/install-deps.sh installs them)")
  return()
endif()
foreach(file test_place test_bad_input test_api test_docs_example)
  add_test(NAME python.${file}
    COMMAND ${GOPLA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py)
  set_tests_properties(python.${file} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${GOPLA_PYTHON_PACKAGE_DIR};GOPLA_BIN=$<TARGET_FILE:gopla>;GOPLA_SHARED_DATA=${GOPLA_SHARED_DATA};PYTHONDONTWRITEBYTECODE=1")
endforeach()
