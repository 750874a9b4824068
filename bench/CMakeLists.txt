# Benchmark programs, one folder per core library (bench/<part>/).
foreach(part IN LISTS ORCHARD_NAV_PARTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
