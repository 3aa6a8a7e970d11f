# Physics checks against published numbers and peer codes; one executable per topic folder.
foreach(dir base hydro/waves hydro/mesh hydro/green hydro/bem hydro/database hydro/dynamics hydro/interaction cost opt studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
