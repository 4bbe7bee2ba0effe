# Box2D 2.4.1 built from source with porebox's patches (third_party_patches/).
# Never vendored: the pristine source comes either from POREBOX_BOX2D_SOURCE (an
# upstream v2.4.1 tarball or unpacked directory) or from Debian's source package
# (`apt-get source box2d`, which needs a deb-src entry; tools/bootstrap adds one).
# The pristine tree is copied, patched and compiled as a static library target
# `box2d` inside the build tree. Re-patched whenever a patch file changes.

set(POREBOX_BOX2D_SOURCE "" CACHE STRING
    "Box2D v2.4.1 source: a .tar.gz/.zip or a directory. Empty: Debian's source package (apt-get source box2d)")

# The source is pinned: upstream's v2.4.1 tarball (github.com/erincatto/box2d, tag
# v2.4.1) is byte for byte Debian's box2d_2.4.1.orig.tar.gz (bookworm's 2.4.1-3 .dsc
# lists this SHA-256), so one hash names both. A directory, or an archive of another
# form (zip), is accepted when the tree's include/ and src/, the files compiled, hash
# to what that tarball unpacks to (Debian's own patches touch only unit-test/ and docs/).
set(POREBOX_BOX2D_ARCHIVE_SHA256 "d6b4650ff897ee1ead27cf77a5933ea197cbeef6705638dd181adc2e816b23c2")
set(POREBOX_BOX2D_TREE_SHA256 "54697317195f835f6f6304049336863ae73fefea01150069c866c7d73f60ceac")

set(_b2_root "${CMAKE_BINARY_DIR}/box2d")
set(_b2_pristine "${_b2_root}/pristine")
set(_b2_patched "${_b2_root}/patched")

function(_b2_find_tree base out)
  file(GLOB_RECURSE _lists LIST_DIRECTORIES false "${base}/*CMakeLists.txt")
  foreach(_l IN LISTS _lists)
    file(STRINGS "${_l}" _hit REGEX "project\\(box2d VERSION 2\\.4\\.1\\)")
    if(_hit)
      get_filename_component(_d "${_l}" DIRECTORY)
      set(${out} "${_d}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

# SHA-256 over "path:sha256\n" of every file under include/ and src/, sorted by path.
function(_b2_tree_hash tree out)
  file(GLOB_RECURSE _files LIST_DIRECTORIES false RELATIVE "${tree}" "${tree}/include/*" "${tree}/src/*")
  list(SORT _files)
  set(_text "")
  foreach(_f IN LISTS _files)
    file(SHA256 "${tree}/${_f}" _h)
    string(APPEND _text "${_f}:${_h}\n")
  endforeach()
  string(SHA256 _sum "${_text}")
  set(${out} "${_sum}" PARENT_SCOPE)
endfunction()

function(_b2_check_archive archive)
  file(SHA256 "${archive}" _h)
  if(NOT _h STREQUAL POREBOX_BOX2D_ARCHIVE_SHA256)
    message(FATAL_ERROR "Box2D source ${archive}: SHA-256 ${_h}, expected ${POREBOX_BOX2D_ARCHIVE_SHA256} "
      "(upstream's v2.4.1 tarball, which is Debian's box2d_2.4.1.orig.tar.gz)")
  endif()
endfunction()

# 1. Pristine source (fetched again when the requested origin changes).
if(POREBOX_BOX2D_SOURCE)
  set(_want "${POREBOX_BOX2D_SOURCE}")
else()
  set(_want "Debian source package box2d 2.4.1")
endif()
if(EXISTS "${_b2_pristine}/.porebox-source")
  file(STRINGS "${_b2_pristine}/.porebox-source" _meta)
  list(GET _meta 1 _had)
  if(NOT _had STREQUAL _want)
    file(REMOVE "${_b2_pristine}/.porebox-source")
    file(REMOVE "${_b2_patched}/.porebox-patches")
  endif()
endif()
if(NOT EXISTS "${_b2_pristine}/.porebox-source")
  file(REMOVE_RECURSE "${_b2_pristine}")
  file(MAKE_DIRECTORY "${_b2_pristine}")
  if(POREBOX_BOX2D_SOURCE)
    if(IS_DIRECTORY "${POREBOX_BOX2D_SOURCE}")
      file(COPY "${POREBOX_BOX2D_SOURCE}/" DESTINATION "${_b2_pristine}/tree")
    elseif(EXISTS "${POREBOX_BOX2D_SOURCE}")
      if(POREBOX_BOX2D_SOURCE MATCHES "\\.tar\\.gz$")
        _b2_check_archive("${POREBOX_BOX2D_SOURCE}")
      endif()
      file(ARCHIVE_EXTRACT INPUT "${POREBOX_BOX2D_SOURCE}" DESTINATION "${_b2_pristine}")
    else()
      message(FATAL_ERROR "POREBOX_BOX2D_SOURCE=${POREBOX_BOX2D_SOURCE}: no such file or directory")
    endif()
    set(_origin "${_want}")
  else()
    find_program(_apt_get apt-get)
    if(NOT _apt_get)
      message(FATAL_ERROR "Box2D source: no POREBOX_BOX2D_SOURCE given and no apt-get to fetch Debian's box2d source package.")
    endif()
    message(STATUS "Box2D source: apt-get source box2d (Debian source package)")
    execute_process(COMMAND ${_apt_get} source box2d
      WORKING_DIRECTORY "${_b2_pristine}"
      RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "apt-get source box2d failed (${_rc}):\n${_err}\n"
        "It needs a deb-src entry and 'apt-get update' (tools/bootstrap does both), "
        "or pass -DPOREBOX_BOX2D_SOURCE=/path/to/box2d-2.4.1.tar.gz")
    endif()
    if(NOT EXISTS "${_b2_pristine}/box2d_2.4.1.orig.tar.gz")
      message(FATAL_ERROR "apt-get source box2d left no box2d_2.4.1.orig.tar.gz in ${_b2_pristine} to verify")
    endif()
    _b2_check_archive("${_b2_pristine}/box2d_2.4.1.orig.tar.gz")
    set(_origin "${_want}")
  endif()
  _b2_find_tree("${_b2_pristine}" _tree)
  if(NOT _tree)
    message(FATAL_ERROR "Box2D source from '${_origin}' holds no Box2D 2.4.1 tree (no CMakeLists.txt with project(box2d VERSION 2.4.1))")
  endif()
  file(WRITE "${_b2_pristine}/.porebox-source" "${_tree}\n${_origin}\n")
endif()
file(STRINGS "${_b2_pristine}/.porebox-source" _meta)
list(GET _meta 0 _b2_tree)
list(GET _meta 1 POREBOX_BOX2D_ORIGIN)
_b2_tree_hash("${_b2_tree}" _tree_sum)
if(NOT _tree_sum STREQUAL POREBOX_BOX2D_TREE_SHA256)
  message(FATAL_ERROR "Box2D source ${_b2_tree} (${POREBOX_BOX2D_ORIGIN}): its include/ and src/ hash to ${_tree_sum}, "
    "expected ${POREBOX_BOX2D_TREE_SHA256} (upstream's v2.4.1 as released)")
endif()

# 2. Patched copy, redone when a patch, the series or apply.sh changes (CONFIGURE_DEPENDS).
file(GLOB _patches CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/third_party_patches/[0-9][0-9]-*"
                   "${CMAKE_SOURCE_DIR}/third_party_patches/series"
                   "${CMAKE_SOURCE_DIR}/third_party_patches/apply.sh")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_patches})
set(_hash_input "")
foreach(_p IN LISTS _patches)
  file(SHA256 "${_p}" _h)
  string(APPEND _hash_input "${_p}:${_h};")
endforeach()
string(SHA256 _patch_hash "${_hash_input}")
set(_stamp "${_b2_patched}/.porebox-patches")
set(_have "")
if(EXISTS "${_stamp}")
  file(READ "${_stamp}" _have)
endif()
if(NOT _have STREQUAL _patch_hash)
  message(STATUS "Box2D: applying third_party_patches to a fresh copy")
  file(REMOVE_RECURSE "${_b2_patched}")
  file(COPY "${_b2_tree}/" DESTINATION "${_b2_patched}")
  execute_process(COMMAND sh "${CMAKE_SOURCE_DIR}/third_party_patches/apply.sh" "${_b2_patched}"
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "third_party_patches/apply.sh failed:\n${_out}${_err}")
  endif()
  file(WRITE "${_stamp}" "${_patch_hash}")
endif()

# 3. The library: Box2D's own source list, our flags, no testbed or unit tests.
file(GLOB_RECURSE _b2_sources "${_b2_patched}/src/*.cpp")
add_library(box2d STATIC ${_b2_sources})
target_include_directories(box2d SYSTEM PUBLIC "${_b2_patched}/include")
target_include_directories(box2d PRIVATE "${_b2_patched}/src")
set_target_properties(box2d PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED YES
                      POSITION_INDEPENDENT_CODE ON)
target_compile_options(box2d PRIVATE -w)
