# The installed tree: `cmake --install` of this build into a scratch prefix (a ctest fixture,
# once per run), then the installed programs and files as a user and a packager see them.
# Needs all three programs.
if(NOT (TARGET deltalab AND TARGET deltasim AND TARGET deltactl))
    return()
endif()
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME Install.IntoScratchPrefix
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${_prefix}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/install_into.cmake)
set_tests_properties(Install.IntoScratchPrefix PROPERTIES FIXTURES_SETUP deltalab_installed
    TIMEOUT 300)

add_executable(deltalab_install_tests test_installed.cpp)
target_compile_definitions(deltalab_install_tests PRIVATE
    DELTALAB_TEST_PREFIX="${_prefix}"
    DELTALAB_EXPECTED_VERSION="${PROJECT_VERSION}"
    DELTALAB_APP_ID="${DELTALAB_APP_ID}"
    DELTALAB_MAN_PAGES=$<BOOL:${DELTALAB_MAN_PAGES}>)
target_link_libraries(deltalab_install_tests PRIVATE deltalab::test_support
    deltalab_qt_test_main Qt6::Test GTest::gtest deltalab::warnings)
gtest_discover_tests(deltalab_install_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED deltalab_installed LABELS install)
