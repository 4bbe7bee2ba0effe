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
# POREBOX_THREADS=1: the porebox processes tests start run on one thread each, as
# ctest -j runs several side by side (tests of threads ask for theirs).
doctest_discover_tests(porebox_tests WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" ADD_LABELS 1
                       PROPERTIES ENVIRONMENT "POREBOX_THREADS=1")

# The suites' labels, which decide what the sanitizers' pass leaves out, checked
# against doctest's own list of each suite's cases.
add_test(NAME "labels: every doctest case of a suite carries the suite as its CTest label"
         COMMAND sh "${CMAKE_SOURCE_DIR}/tools/check_labels" "$<TARGET_FILE:porebox_tests>" "${CMAKE_BINARY_DIR}")

# The rooms' arrows, checked on the sources (the build enforces them through the
# libraries' include directories; this names the offending line).
add_test(NAME "architecture: rooms include only the rooms below them, Box2D only in the engine"
         COMMAND sh "${CMAKE_SOURCE_DIR}/tools/check_rooms" "${CMAKE_SOURCE_DIR}/src")

# Every source compiles on its own, as the unity build would not tell (tools/check_includes:
# about 150 s of one core's compiling, on two; labelled slow, so the sanitizers' pass, which
# compiles the same sources, leaves it out).
add_test(NAME "hygiene: every source of src/ compiles on its own, not through its unity batch's includes"
         COMMAND sh "${CMAKE_SOURCE_DIR}/tools/check_includes" "${CMAKE_SOURCE_DIR}/src" "${CMAKE_BINARY_DIR}" 2)
set_tests_properties("hygiene: every source of src/ compiles on its own, not through its unity batch's includes"
                     PROPERTIES LABELS slow COST 2000)

# porebox's VTK output read by VTK's own XML readers: Debian's python3-vtk9, which
# tools/bootstrap installs for Debian's python3 (another python3 on the PATH may lack it).
find_program(POREBOX_VTK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT POREBOX_VTK_PYTHON)
  find_program(POREBOX_VTK_PYTHON NAMES python3 REQUIRED)
endif()
add_test(NAME "vtk: the bodies, contacts, pore grid and walls read by VTK's XML readers match the run"
         COMMAND "${POREBOX_VTK_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/observe/vtk_read.py" "$<TARGET_FILE:porebox>"
                 "${CMAKE_SOURCE_DIR}")
set_tests_properties("vtk: the bodies, contacts, pore grid and walls read by VTK's XML readers match the run"
                     PROPERTIES LABELS slow)

# The Python package (python/, docs/python.md) against the command line: Debian's
# python3 -m pytest over tests/python, on the package as built in build/python.
if(POREBOX_PYTHON)
  # One CTest entry per file, so that they run side by side under ctest -j.
  set(_pytest_files
      "test_porebox.py|python: scenes, runs byte for byte as the command line's, the series as numpy arrays, Ctrl-C (pytest)"
      "test_simulation.py|python: the live Simulation byte for byte as the command line's, its arrays against the series, callbacks, close and Ctrl-C (pytest)"
      "test_study.py|python: study as the command line's, resumed after SIGKILL and SIGINT to the uninterrupted outputs (pytest)"
      "test_reproduce.py|python: reproduce as the command line's, resumed after SIGKILL, emitted as jobs and collected (pytest)"
      "test_compare_reports.py|tools/compare_reports: moved means, spread ratios and seeds to decide against hand-made reports (pytest)"
      "test_cyclic_first_cycles.py|tools/cyclic_first_cycles: the first cycles' strains and residual ru over the seeds against a hand-made study (pytest)")
  foreach(entry ${_pytest_files})
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 file)
    list(GET parts 1 name)
    add_test(NAME "${name}"
             COMMAND "${POREBOX_VTK_PYTHON}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python/${file}")
    # COST: started first under ctest -j (each takes 15-60 s), not left to the end.
    set_tests_properties("${name}" PROPERTIES LABELS python COST 1000
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;POREBOX_BINARY=$<TARGET_FILE:porebox>;POREBOX_SOURCE_DIR=${CMAKE_SOURCE_DIR};POREBOX_THREADS=1")
  endforeach()
endif()
