# Parameter schemas (no DDS): the table type each core's parameters are described by.
add_library(orchard_nav_parameter_schema STATIC schema.cpp)
target_include_directories(orchard_nav_parameter_schema PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_parameter_schema PRIVATE orchard_nav_warnings)
