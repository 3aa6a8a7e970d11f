target_sources(flapfarm_hydro PRIVATE partial_waves.cc)
