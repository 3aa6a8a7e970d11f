target_sources(flapfarm_hydro PRIVATE
  floating_system.cc
  hydro_database.cc
  layout_database.cc
  mode_transform.cc
  peer_readers.cc
  database_io.cc
  netcdf_guard.cc
  impulse_response.cc
  wamit_writer.cc
  sweep_cache.cc
  wamit_out_reader.cc)
target_link_libraries(flapfarm_hydro PRIVATE PkgConfig::NETCDF)
