# One test executable per source folder; a folder appears here once it has tests.
foreach(dir base hydro/waves hydro/mesh hydro/green hydro/bem hydro/database hydro/dynamics hydro/interaction cost opt studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
