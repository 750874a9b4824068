find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(test_mcap_writer test_mcap_writer.cpp)
target_link_libraries(test_mcap_writer PRIVATE orchard_nav_mcap orchard_nav_warnings ZLIB::ZLIB
                                               GTest::gtest_main)
gtest_discover_tests(test_mcap_writer DISCOVERY_TIMEOUT 120 PROPERTIES LABELS mcap)

# Against the official reader: node + @mcap/core, installed by `npm ci` into a build-tree copy of
# test/mcap/js (package.json and package-lock.json are committed, node_modules is not).
find_program(ORCHARD_NAV_NODE_EXECUTABLE NAMES node nodejs)
find_program(ORCHARD_NAV_NPM_EXECUTABLE NAMES npm)
if(NOT ORCHARD_NAV_NODE_EXECUTABLE)
  message(WARNING "node not found: the @mcap/core interoperability test will be skipped "
                  "(install the Debian packages nodejs npm)")
  set(ORCHARD_NAV_NODE_EXECUTABLE "")
endif()
set(mcap_js_dir ${CMAKE_CURRENT_BINARY_DIR}/js)
foreach(f package.json package-lock.json read_mcap.mjs)
  configure_file(js/${f} ${mcap_js_dir}/${f} COPYONLY)
endforeach()

add_test(NAME mcap_js_npm_ci
         COMMAND ${CMAKE_COMMAND} -DJS_DIR=${mcap_js_dir} -DNPM=${ORCHARD_NAV_NPM_EXECUTABLE}
                 -DPACKAGES=@mcap/core -P ${PROJECT_SOURCE_DIR}/cmake/ensure_node_modules.cmake)
set_tests_properties(mcap_js_npm_ci PROPERTIES FIXTURES_SETUP mcap_js LABELS mcap TIMEOUT 300)

add_executable(test_mcap_js_reader test_mcap_js_reader.cpp)
target_link_libraries(test_mcap_js_reader PRIVATE orchard_nav_mcap orchard_nav_warnings
                                                  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_mcap_js_reader PRIVATE
  ORCHARD_NAV_NODE="${ORCHARD_NAV_NODE_EXECUTABLE}"
  ORCHARD_NAV_MCAP_JS_DIR="${mcap_js_dir}")
gtest_discover_tests(test_mcap_js_reader DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS mcap FIXTURES_REQUIRED mcap_js)
