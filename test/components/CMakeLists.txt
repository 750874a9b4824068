# Component tests: one <component>.cmake per node (track_controller, planner, sim, ...), each
# adding its test_components_<component>* executables when the parts it needs are built.
file(GLOB component_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(file IN LISTS component_test_files)
  include(${file})
endforeach()
