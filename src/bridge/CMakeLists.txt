# The operator HMI bridge: the Foxglove WebSocket protocol (orchard_nav_bridge_core: protocol,
# catalog and per-client sessions, no sockets and no DDS), the websocketpp server with the DDS
# side (orchard_nav_bridge_server) and the executable orchard_nav_bridge. The mission page it
# serves is web/mission/ (plain files, no build step).
find_package(nlohmann_json REQUIRED)
find_path(ORCHARD_NAV_WEBSOCKETPP_INCLUDE websocketpp/server.hpp REQUIRED)
find_path(ORCHARD_NAV_ASIO_INCLUDE asio.hpp REQUIRED)

add_library(orchard_nav_bridge_core STATIC protocol.cpp catalog.cpp session.cpp cdr_check.cpp
                                           auth.cpp bridge_settings_schema.cpp)
target_include_directories(orchard_nav_bridge_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(orchard_nav_bridge_core
  PUBLIC orchard_nav_msgdefs orchard_nav_parameter_schema
  PRIVATE nlohmann_json::nlohmann_json orchard_nav_warnings)
# The bridge's table in docs/parameters.md: the tool (src/components) prints it when built with
# the bridge.
if(TARGET orchard_nav_parameter_tables)
  target_link_libraries(orchard_nav_parameter_tables PRIVATE orchard_nav_bridge_core)
  target_compile_definitions(orchard_nav_parameter_tables PRIVATE ORCHARD_NAV_WITH_BRIDGE)
endif()

# Each transport's instantiation of the websocketpp server in its own file (they compile in
# parallel, and only engine_tls.cpp needs OpenSSL's headers).
find_package(OpenSSL REQUIRED)
add_library(orchard_nav_bridge_server STATIC websocket_server.cpp engine_plain.cpp engine_tls.cpp
                                             http_replies.cpp bridge_node.cpp)
target_include_directories(orchard_nav_bridge_server
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Third-party headers as SYSTEM: their warnings are not ours.
target_include_directories(orchard_nav_bridge_server SYSTEM PRIVATE
  ${ORCHARD_NAV_WEBSOCKETPP_INCLUDE} ${ORCHARD_NAV_ASIO_INCLUDE})
target_compile_definitions(orchard_nav_bridge_server PRIVATE
  ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_
  ORCHARD_NAV_WEB_ROOT="${PROJECT_SOURCE_DIR}/web/mission")
target_link_libraries(orchard_nav_bridge_server
  PUBLIC orchard_nav_bridge_core orchard_nav_ros
  PRIVATE orchard_nav_warnings Threads::Threads OpenSSL::SSL OpenSSL::Crypto)

add_executable(orchard_nav_bridge bridge_main.cpp)
target_link_libraries(orchard_nav_bridge PRIVATE orchard_nav_bridge_server orchard_nav_components
                                                 orchard_nav_warnings)
install(TARGETS orchard_nav_bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Found by the installed bridge as <prefix>/share/orchard_nav/web/mission (bin/../share/…).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/mission DESTINATION ${CMAKE_INSTALL_DATADIR}/orchard_nav/web)
