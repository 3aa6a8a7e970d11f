flapfarm_add_test(NAME validation_opt LABEL validation
  SOURCES surrogate_bem_test.cc floating_system_loads_test.cc floating_surrogate_bem_test.cc
    layout_problem_test.cc floating_design_problem_test.cc
  LIBS flapfarm::opt)
