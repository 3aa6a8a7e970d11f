flapfarm_add_test(NAME validation_hydro_interaction LABEL validation TIMEOUT 900
  SOURCES array_response_test.cc bem_characteristics_test.cc flap_array_test.cc
  LIBS flapfarm::hydro Ceres::ceres)
