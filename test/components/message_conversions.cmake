# The conversions every node shares (message_conversions.hpp) and the log number format, without
# DDS. Included from test/components/CMakeLists.txt.
if(TARGET orchard_nav_components)
  add_executable(test_components_message_conversions
    ${CMAKE_CURRENT_LIST_DIR}/message_conversions_test.cpp)
  target_include_directories(test_components_message_conversions PRIVATE
    ${PROJECT_SOURCE_DIR}/src/components)
  target_link_libraries(test_components_message_conversions PRIVATE
    orchard_nav_components orchard_nav_warnings GTest::gtest_main)
  gtest_discover_tests(test_components_message_conversions DISCOVERY_TIMEOUT 120)
endif()
