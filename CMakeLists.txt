cmake_minimum_required(VERSION 3.20)
project(porebox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POREBOX_TESTS "Build the doctest unit tests" ON)
option(POREBOX_FUZZ "Build the libFuzzer targets (clang; tests/fuzz/run)" OFF)

include(cmake/Box2DFromSource.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

file(GLOB POREBOX_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM POREBOX_SOURCES "${CMAKE_SOURCE_DIR}/src/main.cpp")

add_library(porebox_core STATIC ${POREBOX_SOURCES})
target_include_directories(porebox_core PUBLIC "${CMAKE_SOURCE_DIR}/src")
target_include_directories(porebox_core SYSTEM PUBLIC "${STB_INCLUDE_DIR}")
target_link_libraries(porebox_core PUBLIC box2d Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(porebox_core PRIVATE -Wall -Wextra -Wpedantic)

add_executable(porebox src/main.cpp)
target_link_libraries(porebox PRIVATE porebox_core)

if(POREBOX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks (bench/README.md): built on request only.
add_executable(bench_pressure_solve EXCLUDE_FROM_ALL bench/pressure_solve.cpp)
target_link_libraries(bench_pressure_solve PRIVATE porebox_core)
add_executable(bench_dem EXCLUDE_FROM_ALL bench/dem_step.cpp)
target_link_libraries(bench_dem PRIVATE porebox_core)

# libFuzzer targets (tests/fuzz/run configures a clang build with them).
if(POREBOX_FUZZ)
  foreach(t fuzz_scene fuzz_state_file)
    add_executable(${t} tests/fuzz/${t}.cpp)
    target_include_directories(${t} PRIVATE tests/fuzz)
    target_link_libraries(${t} PRIVATE porebox_core)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
