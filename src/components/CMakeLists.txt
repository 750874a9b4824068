# Components: thin nodes that convert messages and call the core libraries. Every
# *_component.cpp here is part of the library (one per node, see include/orchard_nav/components/).
file(GLOB component_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT component_sources)
  return()
endif()
add_library(orchard_nav_components STATIC ${component_sources})
target_include_directories(orchard_nav_components PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_components
  PUBLIC orchard_nav_ros
  PRIVATE orchard_nav_warnings)
# Core libraries a component needs, when they are part of this build.
foreach(core controller planner perception sim)
  if(TARGET orchard_nav_${core})
    target_link_libraries(orchard_nav_components PUBLIC orchard_nav_${core})
  endif()
endforeach()

# A developer tool, not a node: prints the parameter schemas as the tables of docs/parameters.md
# and checks them against the docs and params/<node>.yaml (ParameterTables test).
add_executable(orchard_nav_parameter_tables tools/parameter_tables_main.cpp)
target_link_libraries(orchard_nav_parameter_tables PRIVATE orchard_nav_components
                                                           orchard_nav_warnings)
