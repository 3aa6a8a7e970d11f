# The CLI under mpirun (issue 17): the BEM sweep and the optimum-separation study on 2 and 3 ranks
# against the serial run, bit for bit, and a sweep resumed after one rank was killed.
# Under ASan, LeakSanitizer reports about 120 kB in 3350 allocations per rank inside Open MPI
# 4.1 (libmpi, libopen-pal and MCA plugins it has unloaded by MPI_Finalize, so most stacks end in
# "<unknown module>" and no suppression can name them). Leak checking is off for these tests
# only; ASan's other checks and UBSan stay on, and the serial CLI tests leak-check the same code.
set(_mpi_environment)
if(FLAPFARM_SANITIZE MATCHES "address")
  set(_mpi_environment ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endif()
flapfarm_add_test(NAME regression_mpi LABEL regression TIMEOUT 300 ${_mpi_environment}
  SOURCES mpi_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(regression_mpi PRIVATE FLAPFARM_CLI="$<TARGET_FILE:flapfarm>"
  FLAPFARM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
target_include_directories(regression_mpi PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(regression_mpi flapfarm)
