# Checks of the project itself: every doc and header link resolves (doc_links_test.cpp), and the
# layering check of cmake/layering.cmake stops a configure whose core library reaches DDS.
add_executable(test_project_doc_links doc_links_test.cpp)
target_compile_definitions(test_project_doc_links PRIVATE
  ORCHARD_NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_project_doc_links PRIVATE orchard_nav_warnings GTest::gtest_main)
gtest_discover_tests(test_project_doc_links DISCOVERY_TIMEOUT 120 PROPERTIES LABELS project)

# The fixture project configures a fake core library; with FIXTURE_CORE_REACHES_DDS it links a
# helper that links the fake ros layer, which links the fake fastrtps.
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture)
add_test(NAME layering_refuses_a_core_library_that_reaches_dds
         COMMAND ${CMAKE_COMMAND} -S ${fixture} -B ${CMAKE_CURRENT_BINARY_DIR}/layering_bad
                 -DORCHARD_NAV_LAYERING=${PROJECT_SOURCE_DIR}/cmake/layering.cmake
                 -DFIXTURE_CORE_REACHES_DDS=ON)
set_tests_properties(layering_refuses_a_core_library_that_reaches_dds PROPERTIES
  LABELS project
  PASS_REGULAR_EXPRESSION
    "fixture_core reaches DDS through fixture_core -> fixture_helper -> fixture_ros")
add_test(NAME layering_accepts_a_core_library_without_dds
         COMMAND ${CMAKE_COMMAND} -S ${fixture} -B ${CMAKE_CURRENT_BINARY_DIR}/layering_good
                 -DORCHARD_NAV_LAYERING=${PROJECT_SOURCE_DIR}/cmake/layering.cmake
                 -DFIXTURE_CORE_REACHES_DDS=OFF)
set_tests_properties(layering_accepts_a_core_library_without_dds PROPERTIES
  LABELS project
  PASS_REGULAR_EXPRESSION "Layering: 3 core libraries checked, none reaches DDS"
  FAIL_REGULAR_EXPRESSION "reaches DDS through")
