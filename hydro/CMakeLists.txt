# flapfarm_hydro: waves, mesh, green, bem, database, dynamics. Each subfolder adds its sources
# to this one library with target_sources.
add_library(flapfarm_hydro STATIC)
add_library(flapfarm::hydro ALIAS flapfarm_hydro)
target_link_libraries(flapfarm_hydro PUBLIC flapfarm::base Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
flapfarm_target_defaults(flapfarm_hydro)
foreach(sub waves mesh green bem database dynamics interaction)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
