flapfarm_add_test(NAME validation_hydro_interaction LABEL validation TIMEOUT 900
  SOURCES bem_characteristics_test.cc flap_array_test.cc
  LIBS flapfarm::hydro)
