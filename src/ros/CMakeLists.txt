# The ROS-style layer on plain Fast DDS: names, parameters, logging, executor, nodes,
# publishers, subscriptions, services, ros_discovery_info.
add_library(orchard_nav_ros STATIC
  ros_args.cpp names.cpp parameters.cpp logger.cpp executor.cpp context.cpp endpoint.cpp
  node.cpp parameter_services.cpp signal_watcher.cpp raw_endpoint.cpp security.cpp rosout.cpp
  schema_parameters.cpp discovery.cpp)
# ROS time ⇄ seconds ⇄ nanoseconds (orchard_nav/ros/time.hpp), for the nodes, runner and soak.
target_sources(orchard_nav_ros PRIVATE time.cpp)
# The types each node uses and ~/get_type_description (type_description_interfaces).
target_sources(orchard_nav_ros PRIVATE node_type_cache.cpp type_description_service.cpp)
target_include_directories(orchard_nav_ros PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_ros
  PUBLIC orchard_nav_msgs orchard_nav_msgdefs orchard_nav_parameter_schema yaml-cpp Threads::Threads
  PRIVATE orchard_nav_warnings)
