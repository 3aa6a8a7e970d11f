# Compile settings shared by every flapfarm target, and helpers to declare tests and benchmarks.

set(FLAPFARM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared notes and original reference data (tests/data/update_from_shared.py copies from it; no test reads it)")
# The reference data every test reads: copies in the project (tests/data/README.md).
set(FLAPFARM_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data")

# Environment entries for a test that runs Debian's python3 over the flapfarm module (tests/python,
# tests/package). In an ASan build (make sanitize) the module needs the ASan runtime loaded before
# python3, which is not built with it: LD_PRELOAD, with libstdc++ (python3 does not load it, and
# without it ASan's __cxa_throw interceptor finds no real one and aborts at the first C++
# exception). Leak checking is off in those Python processes:
# CPython and numpy keep their interpreter-lifetime allocations at exit (`import flapfarm` alone:
# 4698 blocks, every stack in /usr/bin/python3.11 or numpy), and an LSan suppression cannot tell
# them from a leak of the module, whose stacks pass through python3.11 too. flapfarm's own
# allocations are leak-checked by the C++ tests.
set(FLAPFARM_PYTHON_TEST_ENV "")
if(FLAPFARM_SANITIZE MATCHES "address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE _flapfarm_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE _flapfarm_stdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(FLAPFARM_PYTHON_TEST_ENV "LD_PRELOAD=${_flapfarm_asan}:${_flapfarm_stdcxx}"
                               "ASAN_OPTIONS=detect_leaks=0")
endif()

function(flapfarm_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
  if(FLAPFARM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FLAPFARM_SANITIZE)
    string(REPLACE "," ";" _sanitizers "${FLAPFARM_SANITIZE}")
    foreach(_s IN LISTS _sanitizers)
      target_compile_options(${target} PRIVATE -fsanitize=${_s} -fno-omit-frame-pointer)
      # PUBLIC: whoever links a sanitized (static) library needs the runtime too, the installed
      # package's users included (package_consumer_builds_and_runs: undefined __asan_* symbols).
      target_link_options(${target} PUBLIC -fsanitize=${_s})
    endforeach()
    # A sanitizer finding fails the program instead of printing and going on.
    target_compile_options(${target} PRIVATE -fno-sanitize-recover=all)
    # GCC's manual (-fsanitize=address, Instrumentation Options) warns that sanitizers can cause
    # false -Wmaybe-uninitialized warnings: g++ 12 gives 14 of them inside libstdc++'s std::regex
    # (std_function.h, via regex_automaton.h) in the ASan build only; with FLAPFARM_WERROR they
    # would stop the build. The normal build keeps the warning.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    # Under ASan, Eigen 3.4 switches to its hand-made aligned allocator (EIGEN_MALLOC_ALREADY_ALIGNED
    # is 0 when __SANITIZE_ADDRESS__ is defined), but Debian's libceres.a, built without ASan,
    # carries weak copies of Eigen::internal::aligned_malloc that use plain malloc; the link can
    # keep Ceres' copy, and our inlined aligned_free then frees malloc blocks as hand-made ones
    # (heap-buffer-overflow in handmade_aligned_free in SolveFrequency, every BEM solve of the CLI
    # and the Python module). glibc's and ASan's malloc both align to 16 bytes, all Eigen needs
    # here, so the sanitizer build uses plain malloc like the Debian library.
    if(FLAPFARM_SANITIZE MATCHES "address")
      target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
  endif()
endfunction()

# A test's time limit [s] as the build runs it: `seconds` (what a normal build needs, with room)
# times 5 in a sanitizer build. ASan + UBSan make the solvers 2 to 4 times slower, and under
# `make sanitize` on the shared 2-core machine OptimisePacwaveStudy.FindsTheOptimumAndTracesTheFronts
# passed its 600 s limit; a limit reached there says nothing about the sanitizers.
set(FLAPFARM_TEST_TIMEOUT_FACTOR 1)
if(FLAPFARM_SANITIZE)
  set(FLAPFARM_TEST_TIMEOUT_FACTOR 5)
endif()
function(flapfarm_test_timeout seconds out_var)
  math(EXPR _t "${seconds} * ${FLAPFARM_TEST_TIMEOUT_FACTOR}")
  set(${out_var} ${_t} PARENT_SCOPE)
endfunction()

# flapfarm_add_test(NAME <name> LABEL <unit|validation|regression> [TIMEOUT s] [ENVIRONMENT VAR=value]
#                   SOURCES ... LIBS ...)
# One GoogleTest executable; each TEST becomes a CTest test carrying LABEL.
function(flapfarm_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT;ENVIRONMENT" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  flapfarm_target_defaults(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    FLAPFARM_TEST_DATA_DIR="${FLAPFARM_TEST_DATA_DIR}"
    FLAPFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLAPFARM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  flapfarm_test_timeout(${T_TIMEOUT} T_TIMEOUT)
  set(_environment)
  if(T_ENVIRONMENT)
    set(_environment ENVIRONMENT "${T_ENVIRONMENT}")  # one VAR=value
  endif()
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ${_environment}
    DISCOVERY_TIMEOUT 60)
endfunction()

# The source revision baked into the build, so every report can name the code that made it.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE FLAPFARM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FLAPFARM_GIT_REVISION)
  set(FLAPFARM_GIT_REVISION "unknown")
endif()
