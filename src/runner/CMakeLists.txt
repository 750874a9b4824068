# The scenario runner: child processes, missions, recording, evaluation.
# Scenario files and the scene geometry they describe, without DDS (the closed loop uses them).
add_library(orchard_nav_scenario STATIC scenario.cpp scene.cpp)
target_include_directories(orchard_nav_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_scenario PUBLIC orchard_nav_sim orchard_nav_evaluation yaml-cpp
                                           PRIVATE orchard_nav_warnings)

file(GLOB runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM runner_sources ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scene.cpp)
add_library(orchard_nav_runner STATIC ${runner_sources})
target_include_directories(orchard_nav_runner PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_runner PRIVATE orchard_nav_warnings)
target_link_libraries(orchard_nav_runner PUBLIC orchard_nav_scenario)
foreach(dep ros evaluation controller mcap sim)
  if(TARGET orchard_nav_${dep})
    target_link_libraries(orchard_nav_runner PUBLIC orchard_nav_${dep})
  endif()
endforeach()
target_link_libraries(orchard_nav_runner PUBLIC yaml-cpp)
