add_library(fastrtps INTERFACE IMPORTED)
add_library(fixture_ros INTERFACE)
target_link_libraries(fixture_ros INTERFACE fastrtps)
add_library(fixture_geometry INTERFACE)
# A static library with a PRIVATE dependency: the link appears as $<LINK_ONLY:…> in its
# INTERFACE_LINK_LIBRARIES, which the check must see through.
add_library(fixture_core STATIC core.c)
target_link_libraries(fixture_core PUBLIC fixture_geometry)
add_library(fixture_helper INTERFACE)
if(FIXTURE_CORE_REACHES_DDS)
  target_link_libraries(fixture_helper INTERFACE fixture_ros)
endif()
target_link_libraries(fixture_core PRIVATE fixture_helper)
