# flapfarm_studies: config schema and loader, study runner, report writer; and the flapfarm CLI.
add_library(flapfarm_studies STATIC
  array_layout_study.cc
  bem_study.cc
  cli_version.cc
  compare.cc
  config_loader.cc
  design_problem_inputs.cc
  device_config.cc
  device_model.cc
  interaction_config.cc
  database_export.cc
  loads_config.cc
  mesh_file_config.cc
  optimise_config.cc
  optimise_study.cc
  optimum_separation_config.cc
  optimum_separation_study.cc
  output_folder.cc
  plausibility.cc
  platform_config.cc
  floating_system_inputs.cc
  optimise_floating_study.cc
  platform_mooring_study.cc
  progress_printer.cc
  report.cc
  seed_config.cc
  seed_studies.cc
  separation_climates.cc
  resource_study.cc
  run_index.cc
  site_config.cc
  study_config.cc
  study_design_problem.cc
  study_runner.cc
  svg_plot.cc
  sweep_config.cc)
add_library(flapfarm::studies ALIAS flapfarm_studies)
target_link_libraries(flapfarm_studies
  PUBLIC flapfarm::opt flapfarm::hydro flapfarm::cost
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(flapfarm_studies PRIVATE
  FLAPFARM_DATA_DIR="${PROJECT_SOURCE_DIR}/studies")
flapfarm_target_defaults(flapfarm_studies)

# The MPI layer lives in the CLI alone (distributed.h): the libraries never link MPI.
add_executable(flapfarm flapfarm_main.cc distributed.cc)
target_link_libraries(flapfarm PRIVATE flapfarm::studies CLI11::CLI11 MPI::MPI_CXX)
flapfarm_target_defaults(flapfarm)
