flapfarm_add_test(NAME unit_hydro_mesh LABEL unit
  SOURCES array_layout_test.cc body_import_test.cc floating_platform_test.cc mesh_checks_test.cc mesh_generators_test.cc
    mesh_io_test.cc mesh_symmetry_test.cc waterplane_lid_test.cc
  LIBS flapfarm::hydro)
