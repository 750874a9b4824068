# Bridge tests: the protocol core without sockets (GoogleTest), then the built
# orchard_nav_bridge against real clients: @foxglove/ws-protocol + ws in node, and Debian's
# chromium driven by playwright-core for the mission page (npm ci into the build tree, as
# test/mcap does; package.json and package-lock.json are committed, node_modules is not).
find_package(nlohmann_json REQUIRED)

foreach(topic protocol session catalog cdr_check auth)
  add_executable(test_bridge_${topic} test_bridge_${topic}.cpp)
  target_link_libraries(test_bridge_${topic} PRIVATE orchard_nav_bridge_core orchard_nav_warnings
                                                     nlohmann_json::nlohmann_json GTest::gtest_main)
  gtest_discover_tests(test_bridge_${topic} DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge. PROPERTIES LABELS bridge)
endforeach()

# The type-erased CDR endpoints of the ROS-style layer the bridge relays with.
add_executable(test_bridge_raw_endpoint test_bridge_raw_endpoint.cpp)
target_link_libraries(test_bridge_raw_endpoint PRIVATE orchard_nav_ros orchard_nav_bridge_core
                                                       orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_bridge_raw_endpoint DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge TIMEOUT 60)

add_executable(test_bridge_process test_bridge_process.cpp)
target_link_libraries(test_bridge_process PRIVATE orchard_nav_warnings GTest::gtest_main)
target_include_directories(test_bridge_process PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(test_bridge_process PRIVATE
  BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
  PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/bridge.yaml")
add_dependencies(test_bridge_process orchard_nav_bridge)
gtest_discover_tests(test_bridge_process DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge TIMEOUT 90)

add_executable(test_bridge_auth_process test_bridge_auth_process.cpp)
target_link_libraries(test_bridge_auth_process PRIVATE orchard_nav_warnings GTest::gtest_main)
target_include_directories(test_bridge_auth_process PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(test_bridge_auth_process PRIVATE
  BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
  PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/bridge.yaml")
add_dependencies(test_bridge_auth_process orchard_nav_bridge)
gtest_discover_tests(test_bridge_auth_process DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge-security TIMEOUT 90)

# ---- against real clients (node); needs the npm packages of js/package-lock.json ----
find_program(ORCHARD_NAV_NODE_EXECUTABLE NAMES node nodejs)
find_program(ORCHARD_NAV_NPM_EXECUTABLE NAMES npm)
if(NOT ORCHARD_NAV_NODE_EXECUTABLE)
  message(WARNING "node not found: the bridge client and browser tests are skipped "
                  "(install the Debian packages nodejs npm chromium)")
  return()
endif()
set(bridge_js_dir ${CMAKE_CURRENT_BINARY_DIR}/js)
file(GLOB bridge_js_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/js CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/js/*.mjs ${CMAKE_CURRENT_SOURCE_DIR}/js/*.json)
foreach(f IN LISTS bridge_js_files)
  configure_file(js/${f} ${bridge_js_dir}/${f} COPYONLY)
endforeach()
add_test(NAME bridge_js_npm_ci
         COMMAND ${CMAKE_COMMAND} -DJS_DIR=${bridge_js_dir} -DNPM=${ORCHARD_NAV_NPM_EXECUTABLE}
                 "-DPACKAGES=ws;@foxglove/ws-protocol;@foxglove/rosmsg2-serialization;@foxglove/rosmsg;playwright-core"
                 -P ${PROJECT_SOURCE_DIR}/cmake/ensure_node_modules.cmake)
set_tests_properties(bridge_js_npm_ci PROPERTIES FIXTURES_SETUP bridge_js LABELS bridge TIMEOUT 300)

add_executable(test_bridge_foxglove_client test_bridge_foxglove_client.cpp)
target_link_libraries(test_bridge_foxglove_client PRIVATE orchard_nav_ros orchard_nav_warnings
                                                          nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_bridge_foxglove_client PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(test_bridge_foxglove_client PRIVATE
  BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
  NODE_PATH="${ORCHARD_NAV_NODE_EXECUTABLE}"
  BRIDGE_JS_DIR="${bridge_js_dir}")
add_dependencies(test_bridge_foxglove_client orchard_nav_bridge)
gtest_discover_tests(test_bridge_foxglove_client DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge FIXTURES_REQUIRED bridge_js TIMEOUT 90)

# wss:// and https://: credentials and certificate trust (openssl makes the certificate).
add_executable(test_bridge_tls test_bridge_tls.cpp)
target_link_libraries(test_bridge_tls PRIVATE orchard_nav_warnings nlohmann_json::nlohmann_json
                                              GTest::gtest_main)
target_include_directories(test_bridge_tls PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(test_bridge_tls PRIVATE
  BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
  PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/bridge.yaml"
  NODE_PATH="${ORCHARD_NAV_NODE_EXECUTABLE}"
  BRIDGE_JS_DIR="${bridge_js_dir}")
add_dependencies(test_bridge_tls orchard_nav_bridge)
gtest_discover_tests(test_bridge_tls DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge-security FIXTURES_REQUIRED bridge_js TIMEOUT 90)

add_executable(test_bridge_page_codec test_bridge_page_codec.cpp)
target_link_libraries(test_bridge_page_codec PRIVATE orchard_nav_bridge_core orchard_nav_warnings
                                                     nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_bridge_page_codec PRIVATE
  NODE_PATH="${ORCHARD_NAV_NODE_EXECUTABLE}"
  BRIDGE_JS_DIR="${bridge_js_dir}"
  WEB_DIR="${PROJECT_SOURCE_DIR}/web/mission")
gtest_discover_tests(test_bridge_page_codec DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge FIXTURES_REQUIRED bridge_js TIMEOUT 60)

# The mission page in Debian's chromium, with the sim and the track controller.
find_program(ORCHARD_NAV_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(NOT ORCHARD_NAV_CHROMIUM_EXECUTABLE)
  message(WARNING "chromium not found: the mission page browser test is skipped")
  return()
endif()
if(NOT TARGET orchard_nav_sim_node OR NOT TARGET orchard_nav_track_controller)
  return()
endif()
add_executable(test_bridge_mission_page test_bridge_mission_page.cpp)
target_link_libraries(test_bridge_mission_page PRIVATE orchard_nav_ros orchard_nav_warnings
                                                       nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_bridge_mission_page PRIVATE
  BRIDGE_PATH="$<TARGET_FILE:orchard_nav_bridge>"
  SIM_PATH="$<TARGET_FILE:orchard_nav_sim_node>"
  TRACK_CONTROLLER_PATH="$<TARGET_FILE:orchard_nav_track_controller>"
  PARAMS_DIR="${PROJECT_SOURCE_DIR}/params"
  NODE_PATH="${ORCHARD_NAV_NODE_EXECUTABLE}"
  CHROMIUM_PATH="${ORCHARD_NAV_CHROMIUM_EXECUTABLE}"
  BRIDGE_JS_DIR="${bridge_js_dir}")
add_dependencies(test_bridge_mission_page orchard_nav_bridge orchard_nav_sim_node
                 orchard_nav_track_controller)
gtest_discover_tests(test_bridge_mission_page DISCOVERY_TIMEOUT 120 TEST_PREFIX bridge.
                     PROPERTIES LABELS bridge FIXTURES_REQUIRED bridge_js TIMEOUT 120 RUN_SERIAL TRUE)
