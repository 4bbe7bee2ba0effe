find_package(doctest REQUIRED)
include(doctest)

file(GLOB POREBOX_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(porebox_tests main.cpp ${POREBOX_TEST_SOURCES})
target_link_libraries(porebox_tests PRIVATE porebox_core doctest::doctest)
target_include_directories(porebox_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(porebox_tests PRIVATE
  POREBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  POREBOX_BINARY="$<TARGET_FILE:porebox>")
add_dependencies(porebox_tests porebox)
# One CTest entry per doctest case, so ctest's summary counts real checks.
doctest_discover_tests(porebox_tests WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
