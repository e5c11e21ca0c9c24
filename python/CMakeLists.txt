# The Python module `import cablenet` (docs/python.md): the extension cablenet._cablenet and
# the package around it, in ${CMAKE_BINARY_DIR}/python/cablenet (PYTHONPATH=build/python), and
# installed into Python's site-packages by `cmake --install`. On by default when pybind11 is
# found for Debian's python3 (scripts/install-deps.sh installs both).

# Debian's interpreter, which sees Debian's python3-numpy and python3-pytest: another python3
# may come first on PATH. -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
# Off in the sanitizer and fuzz builds: an instrumented extension needs the sanitizer's runtime
# loaded before Python itself.
set(CABLENET_PYTHON_DEFAULT ${pybind11_FOUND})
if(CABLENET_SANITIZE OR CABLENET_FUZZ)
  set(CABLENET_PYTHON_DEFAULT OFF)
endif()
option(CABLENET_PYTHON "Build the Python module (needs pybind11 and Python's headers)" ${CABLENET_PYTHON_DEFAULT})
if(NOT CABLENET_PYTHON)
  message(STATUS "cablenet: Python module off (-DCABLENET_PYTHON=ON with pybind11 for ${Python_EXECUTABLE})")
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "CABLENET_PYTHON is ON but pybind11 was not found (scripts/install-deps.sh installs it)")
endif()
message(STATUS "cablenet: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# The commands' static library goes into the extension: position-independent code (the
# shared libcablenet is already). Semantic interposition is what -fPIC alone would add (calls
# to the library's own functions kept replaceable at load time, so not inlined across);
# nothing interposes them (docs/python.md, "Building": bench figures).
set_target_properties(cablenet_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(cablenet_cli PRIVATE -fno-semantic-interposition)

set(CABLENET_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/cablenet)
# NO_EXTRAS: no link-time optimisation of the module's own few files (the libraries are not
# LTO objects, so it gains nothing and costs a serial LTRANS pass at every link).
pybind11_add_module(_cablenet NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp ${CMAKE_CURRENT_SOURCE_DIR}/histories.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/module_registry.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/python_errors.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/simulation_handle.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/topology_handle.cpp)
target_link_libraries(_cablenet PRIVATE cablenet_cli)
target_compile_options(_cablenet PRIVATE ${CABLENET_WARNINGS})
set_target_properties(_cablenet PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CABLENET_PYTHON_PACKAGE})
# The package's Python files beside the extension (copied again when they change).
file(GLOB CABLENET_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cablenet/*.py)
foreach(f ${CABLENET_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CABLENET_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# Under the install prefix, in the folder Debian's python3 reads for that prefix: with the
# default /usr/local, /usr/local/lib/python3.X/dist-packages is on its sys.path, so
# `cmake --install build` makes `import cablenet` work; with --prefix P, set
# PYTHONPATH=P/lib/python3.X/dist-packages. Never outside the prefix (a test install into a
# temporary prefix leaves the system alone).
set(CABLENET_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE PATH "Where cmake --install puts the package cablenet (relative: under the prefix)")
# The installed extension finds the installed libcablenet relative to itself, so the prefix
# may be chosen at install time (cmake --install --prefix P).
if(IS_ABSOLUTE "${CABLENET_PYTHON_INSTALL_DIR}")
  set_target_properties(_cablenet PROPERTIES INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
else()
  file(RELATIVE_PATH CABLENET_PYTHON_TO_LIB /prefix/${CABLENET_PYTHON_INSTALL_DIR}/cablenet
       /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(_cablenet PROPERTIES INSTALL_RPATH "$ORIGIN/${CABLENET_PYTHON_TO_LIB}")
endif()
install(TARGETS _cablenet LIBRARY DESTINATION ${CABLENET_PYTHON_INSTALL_DIR}/cablenet)
install(FILES ${CABLENET_PYTHON_FILES} DESTINATION ${CABLENET_PYTHON_INSTALL_DIR}/cablenet)

# pytest under the same interpreter, on the package in the build tree (tests/python), with the
# test plug-ins of tests/plugins (built into test_plugins/ by the top CMakeLists.txt).
add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
set_tests_properties(python PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CABLENET_BINARY=$<TARGET_FILE:cablenet>;CABLENET_TEST_PLUGIN_DIR=${CMAKE_BINARY_DIR}/test_plugins")
