flapfarm_add_test(NAME unit_hydro_database LABEL unit
  SOURCES database_io_test.cc layout_database_test.cc mode_transform_test.cc
          peer_readers_test.cc sweep_cache_test.cc wamit_out_reader_test.cc
          impulse_response_test.cc wamit_writer_test.cc netcdf_guard_test.cc
  LIBS flapfarm::hydro PkgConfig::NETCDF)
