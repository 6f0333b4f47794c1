find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TRIBOSPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tribosph_tests ${TRIBOSPH_TEST_SOURCES})
target_link_libraries(tribosph_tests PRIVATE tribosph_core GTest::gtest_main)
target_compile_definitions(tribosph_tests PRIVATE
    TRIBOSPH_BINARY="$<TARGET_FILE:tribosph>"
    TRIBOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tribosph_tests tribosph)
gtest_discover_tests(tribosph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
