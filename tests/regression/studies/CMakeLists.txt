# The flapfarm CLI run as a user runs it: exit codes, messages, and the shipped studies' headline
# numbers against golden values.
flapfarm_add_test(NAME regression_cli LABEL regression
  SOURCES cli_test.cc seed_studies_test.cc optimum_separation_test.cc mesh_import_test.cc
    report_layout_test.cc array_layout_test.cc optimise_floating_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(regression_cli PRIVATE FLAPFARM_CLI="$<TARGET_FILE:flapfarm>")
target_include_directories(regression_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(regression_cli flapfarm)
