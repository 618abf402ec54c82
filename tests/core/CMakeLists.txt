# deltalab_core_tests: every tests/core/test_*.cpp, linked against deltalab::core only.
file(GLOB DELTALAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(deltalab_core_tests ${DELTALAB_CORE_TESTS})
target_link_libraries(deltalab_core_tests PRIVATE deltalab::core deltalab::warnings GTest::gtest_main)
target_compile_definitions(deltalab_core_tests PRIVATE
    DELTALAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DELTALAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(deltalab_core_tests DISCOVERY_TIMEOUT 60)
