# The exported databases opened as their users open them: Debian's python3 with xarray, netCDF4,
# h5py and numpy (scripts/debian-packages.txt) runs tests/python/test_exports.py, which first
# runs `flapfarm bem` and `flapfarm db convert` itself. Not skipped when a package is missing:
# the test fails and says which.
find_program(FLAPFARM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FLAPFARM_PYTHON3)
  find_program(FLAPFARM_PYTHON3 python3)
endif()
if(NOT FLAPFARM_PYTHON3)
  set(FLAPFARM_PYTHON3 python3)
endif()
add_test(NAME PythonExports.XarrayAndH5pyReadEveryExportedDatabase
  COMMAND ${FLAPFARM_PYTHON3} -m pytest -q -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/test_exports.py
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
flapfarm_test_timeout(1200 _exports_timeout)
set_tests_properties(PythonExports.XarrayAndH5pyReadEveryExportedDatabase PROPERTIES
  LABELS regression TIMEOUT ${_exports_timeout}
  FAIL_REGULAR_EXPRESSION "[0-9]+ (skipped|xfailed)"
  ENVIRONMENT "FLAPFARM_CLI=$<TARGET_FILE:flapfarm>;FLAPFARM_TEST_DATA_DIR=${FLAPFARM_TEST_DATA_DIR};FLAPFARM_EXPORT_OUT=${CMAKE_CURRENT_BINARY_DIR}/exports")

# pytest over the Python package (python/), from the build tree: PYTHONPATH points at
# ${PROJECT_BINARY_DIR}/python, FLAPFARM_CLI at this build's CLI. A test must not skip: a run whose
# summary reports a skipped test fails, and without the module one test fails saying why.
if(NOT FLAPFARM_PYTHON_FOUND)
  add_test(NAME python_module_not_built
    COMMAND sh -c "echo 'flapfarm Python module not built: install pybind11-dev and python3-dev (scripts/debian-packages.txt) and configure again' >&2; exit 1")
  set_tests_properties(python_module_not_built PROPERTIES LABELS unit)
  return()
endif()

function(flapfarm_add_pytest name label)
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  flapfarm_test_timeout(600 _timeout)
  set_tests_properties(${name} PROPERTIES
    LABELS ${label}
    TIMEOUT ${_timeout}
    FAIL_REGULAR_EXPRESSION "[0-9]+ (skipped|xfailed)"
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;FLAPFARM_CLI=$<TARGET_FILE:flapfarm>;FLAPFARM_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2")
  if(FLAPFARM_PYTHON_TEST_ENV)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT ${FLAPFARM_PYTHON_TEST_ENV})
  endif()
endfunction()

flapfarm_add_pytest(python_unit unit test_dataset.py test_errors.py test_readme.py)
flapfarm_add_pytest(python_cli regression test_bem_cli.py test_study.py test_design.py)
