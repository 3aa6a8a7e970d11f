# The CMake package and the installed Python package: install this build into a prefix in the build
# folder, then build and run examples/consumer against it with find_package(flapfarm), and import
# the installed Python module from there.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME package_install
  COMMAND sh -c "rm -rf '${_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_prefix}'")
add_test(NAME package_consumer_builds_and_runs
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${PROJECT_SOURCE_DIR}/examples/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
                    -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    --test-command ${CMAKE_CURRENT_BINARY_DIR}/consumer/flapfarm_consumer)
flapfarm_test_timeout(300 _install_timeout)
flapfarm_test_timeout(600 _consumer_timeout)
flapfarm_test_timeout(120 _import_timeout)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP flapfarm_package
                                                 LABELS regression TIMEOUT ${_install_timeout})
set_tests_properties(package_consumer_builds_and_runs PROPERTIES
  FIXTURES_REQUIRED flapfarm_package LABELS regression TIMEOUT ${_consumer_timeout}
  PASS_REGULAR_EXPRESSION "A = [-0-9.e+]+ kg m\\^2")
if(FLAPFARM_PYTHON_FOUND)
  add_test(NAME package_python_imports_from_prefix
    COMMAND ${Python3_EXECUTABLE} -c
      "import flapfarm, sys; assert flapfarm.__file__.startswith(sys.argv[1]), flapfarm.__file__; mesh, modes = flapfarm.flap_mesh(panel_size_m=3.0); print(flapfarm.version(), mesh)"
      ${_prefix})
  set_tests_properties(package_python_imports_from_prefix PROPERTIES
    FIXTURES_REQUIRED flapfarm_package LABELS regression TIMEOUT ${_import_timeout}
    ENVIRONMENT "PYTHONPATH=${_prefix}/${FLAPFARM_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1")
  if(FLAPFARM_PYTHON_TEST_ENV)
    set_property(TEST package_python_imports_from_prefix APPEND PROPERTY ENVIRONMENT
                 ${FLAPFARM_PYTHON_TEST_ENV})
  endif()
endif()
