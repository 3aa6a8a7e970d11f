flapfarm_add_test(NAME unit_hydro_interaction LABEL unit
  SOURCES characteristics_test.cc graf_test.cc interaction_solver_test.cc
  LIBS flapfarm::hydro Ceres::ceres)
