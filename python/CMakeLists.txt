# The Python package: python/porebox (pure Python) and its C++ side _porebox, linked
# with the same room libraries as the command line. Both land in build/python/porebox,
# which tools/bootstrap puts on Debian python3's path (a .pth file).
add_library(_porebox MODULE module.cpp simulation.cpp)
target_link_libraries(_porebox PRIVATE porebox_app pybind11::module)
target_compile_options(_porebox PRIVATE ${POREBOX_WARNINGS})
# The command line the package's study() and reproduce() start for each test.
target_compile_definitions(_porebox PRIVATE POREBOX_BINARY_PATH="$<TARGET_FILE:porebox>")
set_target_properties(_porebox PROPERTIES PREFIX "" SUFFIX "${PYTHON_MODULE_EXTENSION}"
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python/porebox")
file(GLOB _porebox_py CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/porebox/*.py")
foreach(f ${_porebox_py})
  get_filename_component(n ${f} NAME)
  configure_file(${f} "${CMAKE_BINARY_DIR}/python/porebox/${n}" COPYONLY)
endforeach()
