# The rooms of porebox, one static library each. A room sees the headers of the rooms
# it links and no others: each exposes only build/rooms/<room>/, where <room> links to
# src/<room>, so `#include "engine/dem_world.h"` compiles only in a room that links the
# engine. Box2D is linked privately by the engine alone. Arrows run one way:
#   base <- scene <- fluid; base <- engine; engine, scene <- specimen <- observe
#   (with fluid) <- sim <- batch <- studies, paper <- app
# (a test checks the sources say the same: tools/check_rooms).

function(porebox_room name)
  cmake_parse_arguments(ROOM "" "" "USES;PRIVATE_USES" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  list(REMOVE_ITEM _sources "${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp")
  add_library(porebox_${name} STATIC ${_sources})
  set(_include "${CMAKE_BINARY_DIR}/rooms/${name}")
  file(MAKE_DIRECTORY "${_include}")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/${name}" "${_include}/${name}" SYMBOLIC)
  target_include_directories(porebox_${name} PUBLIC "${_include}")
  target_link_libraries(porebox_${name} PUBLIC ${ROOM_USES} PRIVATE ${ROOM_PRIVATE_USES})
  target_compile_options(porebox_${name} PRIVATE ${POREBOX_WARNINGS})
endfunction()

porebox_room(base     USES Threads::Threads)
porebox_room(scene    USES porebox_base nlohmann_json::nlohmann_json)
porebox_room(engine   USES porebox_base PRIVATE_USES box2d)
porebox_room(fluid    USES porebox_scene Eigen3::Eigen)
porebox_room(specimen USES porebox_engine porebox_scene)
porebox_room(observe  USES porebox_specimen porebox_fluid)
porebox_room(sim      USES porebox_observe)
porebox_room(batch    USES porebox_sim)
porebox_room(studies  USES porebox_batch)
porebox_room(paper    USES porebox_batch)
porebox_room(app      USES porebox_studies porebox_paper)
target_include_directories(porebox_observe SYSTEM PRIVATE "${STB_INCLUDE_DIR}")

# Everything a tool built on porebox links (tests, benchmarks, the executable).
add_library(porebox_all INTERFACE)
target_link_libraries(porebox_all INTERFACE porebox_app)

add_executable(porebox app/main.cpp)
target_link_libraries(porebox PRIVATE porebox_app)
target_compile_options(porebox PRIVATE ${POREBOX_WARNINGS})
# ./build/porebox, where the README and the tools call it.
set_target_properties(porebox PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
