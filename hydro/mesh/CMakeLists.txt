target_sources(flapfarm_hydro PRIVATE
  array_layout.cc
  body_import.cc
  mesh.cc
  floating_platform.cc
  mesh_checks.cc
  mesh_generators.cc
  mesh_io.cc
  mesh_properties.cc
  mesh_symmetry.cc
  mesh_transform.cc
  point_index.cc
  waterplane_lid.cc)
