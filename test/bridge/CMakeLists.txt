# Bridge tests: the protocol core without sockets (GoogleTest), then the built
# orchard_nav_bridge against real clients: @foxglove/ws-protocol + ws in node, and Debian's
# chromium driven by playwright-core for the mission page (npm ci into the build tree, as
# test/mcap does; package.json and package-lock.json are committed, node_modules is not).
find_package(nlohmann_json REQUIRED)

foreach(topic protocol session catalog)
  add_executable(test_bridge_${topic} test_bridge_${topic}.cpp)
  target_link_libraries(test_bridge_${topic} PRIVATE orchard_nav_bridge_core orchard_nav_warnings
                                                     nlohmann_json::nlohmann_json GTest::gtest_main)
  gtest_discover_tests(test_bridge_${topic} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS bridge)
endforeach()
