find_package(doctest REQUIRED)
include(doctest)

# The tests mirror src/: tests/<room>/test_*.cpp. Engine tests may include Box2D
# (they check the patches); the rest see porebox through its rooms' headers.
file(GLOB_RECURSE POREBOX_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp")
add_executable(porebox_tests main.cpp ${POREBOX_TEST_SOURCES})
target_link_libraries(porebox_tests PRIVATE porebox_all box2d doctest::doctest)
target_include_directories(porebox_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(porebox_tests PRIVATE ${POREBOX_WARNINGS})
target_compile_definitions(porebox_tests PRIVATE
  POREBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  POREBOX_BINARY="$<TARGET_FILE:porebox>")
add_dependencies(porebox_tests porebox)
# One CTest entry per doctest case, so ctest's summary counts real checks; each is
# labelled with its doctest test suite ("slow": whole runs, left out under the
# sanitizers).
doctest_discover_tests(porebox_tests WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" ADD_LABELS 1)

# The rooms' arrows, checked on the sources (the build enforces them through the
# libraries' include directories; this names the offending line).
add_test(NAME "architecture: rooms include only the rooms below them, Box2D only in the engine"
         COMMAND sh "${CMAKE_SOURCE_DIR}/tools/check_rooms" "${CMAKE_SOURCE_DIR}/src")
