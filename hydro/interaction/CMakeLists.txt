target_sources(flapfarm_hydro PRIVATE
  bem_characteristics.cc body_characteristics.cc graf.cc interaction_solver.cc linton_evans.cc
  partial_waves.cc)
