cmake_minimum_required(VERSION 3.20)
project(cablenet VERSION 0.2.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(COLAMD_LIBRARY colamd REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

set(CABLENET_WARNINGS -Wall -Wextra)

# AVX2 code (x86-64-v3) when the building machine runs it: the Dual<W> derivative arithmetic
# and Eigen's kernels vectorise 4 wide instead of 2, 9% off the paper case (docs/performance.md).
# g++ then also fuses multiply-adds (its default -ffp-contract=fast), so histories differ from
# a portable build's at rounding level (1e-8 relative, within the Newton tolerance); each build
# is deterministic. -DCABLENET_PORTABLE=ON builds for any x86-64 (binaries for other machines).
option(CABLENET_PORTABLE "Build for any x86-64 CPU instead of x86-64-v3 (AVX2, FMA, BMI2)" OFF)
set(CABLENET_ARCH "default")
if(NOT CABLENET_PORTABLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs("int main() {
    __builtin_cpu_init();
    return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") &&
           __builtin_cpu_supports(\"bmi2\") ? 0 : 1;
  }" CABLENET_CPU_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(CABLENET_CPU_RUNS_X86_64_V3)
    add_compile_options(-march=x86-64-v3)
    set(CABLENET_ARCH "x86-64-v3")
  endif()
endif()
message(STATUS "cablenet: instruction set ${CABLENET_ARCH}")

# Sanitizer and fuzzing builds (docs/reliability.md). Both instrument every target, so the
# library, the CLI and the tests are checked alike; both keep assert() on (-UNDEBUG), since a
# failed assertion is a bug the sanitizers should stop at too.
# -g1 (line tables only): the reports keep every frame's file and line; full -g costs 35-40% more
# compile time under the sanitizers and adds nothing a report prints.
option(CABLENET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (-O1)" OFF)
option(CABLENET_FUZZ "Build the libFuzzer target cablenet_fuzz_loader (clang only; implies ASan/UBSan)" OFF)
if(CABLENET_SANITIZE OR CABLENET_FUZZ)
  add_compile_options(-O1 -g1 -UNDEBUG -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # g++ 12 with -fsanitize reports false "may be used uninitialized" inside libstdc++ (<regex>).
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(CABLENET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CABLENET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

file(GLOB_RECURSE CABLENET_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/solver/*.cpp
     ${CMAKE_SOURCE_DIR}/elements/*.cpp ${CMAKE_SOURCE_DIR}/topologies/*.cpp
     ${CMAKE_SOURCE_DIR}/io/*.cpp ${CMAKE_SOURCE_DIR}/run/*.cpp
     ${CMAKE_SOURCE_DIR}/study/*.cpp)
list(FILTER CABLENET_SOURCES EXCLUDE REGEX "/study/mpi/")  # libcablenet_study_mpi, below
# The commit the binary was built from (core/build_info.hpp), refreshed at every build but
# rewritten only when it changed.
set(CABLENET_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(cablenet_build_info
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -DOUTPUT=${CABLENET_BUILD_INFO} -DVERSION=${PROJECT_VERSION}
                          -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake
                  BYPRODUCTS ${CABLENET_BUILD_INFO}
                  COMMENT "cablenet: recording the source commit")
# libcablenet.so, shared so that the stock program, a user's main(), the Python module and
# every plug-in (core/plugin_api.hpp) use one copy of it: one registry type, one set of element
# base classes (docs/extending.md). The SONAME carries major.minor, which break the ABI before 1.0.
add_library(cablenet_lib SHARED ${CABLENET_SOURCES} ${CABLENET_BUILD_INFO})
add_dependencies(cablenet_lib cablenet_build_info)
set_target_properties(cablenet_lib PROPERTIES OUTPUT_NAME cablenet EXPORT_NAME cablenet
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(cablenet_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/cablenet> ${KLU_INCLUDE_DIR})
target_link_libraries(cablenet_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
                      PRIVATE ${KLU_LIBRARY} ${AMD_LIBRARY} ${COLAMD_LIBRARY} ${BTF_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})
# Calls inside the library stay direct (and inlinable) as in a static build: nothing may
# interpose its functions.
target_compile_options(cablenet_lib PRIVATE ${CABLENET_WARNINGS} -fno-semantic-interposition)
# The instruction set changes the layout of the element classes (Eigen's alignment): code
# built against the installed package gets the same (core/plugin_api.hpp refuses a mismatch).
if(CABLENET_ARCH STREQUAL "x86-64-v3")
  target_compile_options(cablenet_lib INTERFACE $<INSTALL_INTERFACE:-march=x86-64-v3>)
endif()

# `cablenet study` looks for libcablenet_study_mpi beside the program, then in the installed
# library folder (study/case_distributor.cpp).
file(RELATIVE_PATH CABLENET_LIB_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_source_files_properties(${CMAKE_SOURCE_DIR}/study/case_distributor.cpp PROPERTIES
                            COMPILE_DEFINITIONS CABLENET_LIB_FROM_BIN="${CABLENET_LIB_FROM_BIN}")

# Studies across machines under mpirun (docs/studies.md): its own library, which `cablenet study`
# dlopen()s only under mpirun, so that neither the program nor libcablenet links libmpi (start-up
# time of `cablenet run`). Built into the program's folder, where the program finds it.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no libmpi_cxx (deprecated C++ bindings)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  set(CABLENET_MPI_DEFAULT ON)
else()
  set(CABLENET_MPI_DEFAULT OFF)
endif()
option(CABLENET_MPI "Build libcablenet_study_mpi: 'mpirun -n K cablenet study' spreads a study over K ranks"
       ${CABLENET_MPI_DEFAULT})
if(CABLENET_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(cablenet_study_mpi MODULE ${CMAKE_SOURCE_DIR}/study/mpi/mpi_case_distributor.cpp)
  target_link_libraries(cablenet_study_mpi PRIVATE cablenet_lib MPI::MPI_CXX)
  target_compile_options(cablenet_study_mpi PRIVATE ${CABLENET_WARNINGS})
  set_target_properties(cablenet_study_mpi PROPERTIES PREFIX "lib" OUTPUT_NAME cablenet_study_mpi
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} INSTALL_RPATH "$ORIGIN")
  install(TARGETS cablenet_study_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
message(STATUS "cablenet: MPI studies (CABLENET_MPI) ${CABLENET_MPI}")

# The conformance kit (conformance/element_conformance.hpp): the checks of the built-in
# elements for a plug-in's, installed as cablenet::conformance (docs/extending.md).
add_library(cablenet_conformance SHARED ${CMAKE_SOURCE_DIR}/conformance/element_conformance.cpp)
set_target_properties(cablenet_conformance PROPERTIES EXPORT_NAME conformance VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(cablenet_conformance PUBLIC cablenet_lib)
target_compile_options(cablenet_conformance PRIVATE ${CABLENET_WARNINGS})

# The commands (apps/commands.hpp) are a library of their own, so that a main() other than
# apps/main.cpp -- a user's, or the tests -- runs them with its own element registry.
file(GLOB_RECURSE CABLENET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
list(FILTER CABLENET_APP_SOURCES EXCLUDE REGEX "/apps/main\\.cpp$")
set(CABLENET_SCRIPTS_DIR ${CMAKE_INSTALL_DATADIR}/cablenet/scripts)
file(RELATIVE_PATH CABLENET_SCRIPTS_FROM_BIN /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CABLENET_SCRIPTS_DIR})
add_library(cablenet_cli STATIC ${CABLENET_APP_SOURCES})
target_link_libraries(cablenet_cli PUBLIC cablenet_lib cablenet_conformance)
target_compile_options(cablenet_cli PRIVATE ${CABLENET_WARNINGS})
target_compile_definitions(cablenet_cli PRIVATE CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"  # the bench's cases
                                                CABLENET_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                                                CABLENET_ARCH="${CABLENET_ARCH}"  # cablenet bench
                                                # cablenet plot and study's figure scripts: the
                                                # installed copies (from the program's folder), else
                                                # the source tree's (apps/python_script.hpp)
                                                CABLENET_INSTALLED_SCRIPTS="${CABLENET_SCRIPTS_FROM_BIN}"
                                                CABLENET_SOURCE_SCRIPTS="${CMAKE_SOURCE_DIR}/scripts")
add_executable(cablenet ${CMAKE_SOURCE_DIR}/apps/main.cpp)
target_link_libraries(cablenet PRIVATE cablenet_cli)
target_compile_options(cablenet PRIVATE ${CABLENET_WARNINGS})

# Google Benchmark micro-benchmarks, only when find_package(benchmark) succeeds.
add_subdirectory(bench)

enable_testing()
file(GLOB_RECURSE CABLENET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
list(FILTER CABLENET_TEST_SOURCES EXCLUDE REGEX "/tests/(fuzz|plugins|install)/")  # built below, or outside the tree
if(CABLENET_SANITIZE OR CABLENET_FUZZ)
  # Its counting malloc replaces the one ASan must own; the normal build checks allocations.
  list(FILTER CABLENET_TEST_SOURCES EXCLUDE REGEX "/tests/unit/no_allocation_test\\.cpp$")
endif()
add_executable(cablenet_tests ${CABLENET_TEST_SOURCES})
target_link_libraries(cablenet_tests PRIVATE cablenet_cli Catch2::Catch2)
target_compile_options(cablenet_tests PRIVATE ${CABLENET_WARNINGS})
target_compile_definitions(cablenet_tests PRIVATE CABLENET_BINARY="$<TARGET_FILE:cablenet>"
                                                  CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/cli/plugin_test.cpp PROPERTIES
                            COMPILE_DEFINITIONS CABLENET_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(cablenet_tests cablenet)
# The plug-ins tests/cli/plugin_test.cpp loads: one that works and one for each way one can fail.
foreach(plugin good api_mismatch abi_mismatch no_entry duplicate_type throws)
  add_library(cablenet_test_plugin_${plugin} MODULE ${CMAKE_SOURCE_DIR}/tests/plugins/${plugin}.cpp)
  target_link_libraries(cablenet_test_plugin_${plugin} PRIVATE cablenet_lib)
  target_compile_options(cablenet_test_plugin_${plugin} PRIVATE ${CABLENET_WARNINGS})
  set_target_properties(cablenet_test_plugin_${plugin} PROPERTIES PREFIX "" OUTPUT_NAME ${plugin}
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
  add_dependencies(cablenet_tests cablenet_test_plugin_${plugin})
endforeach()
# The example's towfish (examples/custom_body/towfish.cpp, the same source an installed user
# builds) as a test plug-in: tests/validation/towfish_test.cpp checks its claims in this suite.
add_library(cablenet_test_plugin_towfish MODULE ${CMAKE_SOURCE_DIR}/examples/custom_body/towfish.cpp)
target_link_libraries(cablenet_test_plugin_towfish PRIVATE cablenet_lib)
target_compile_options(cablenet_test_plugin_towfish PRIVATE ${CABLENET_WARNINGS})
set_target_properties(cablenet_test_plugin_towfish PROPERTIES PREFIX "" OUTPUT_NAME towfish
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
add_dependencies(cablenet_tests cablenet_test_plugin_towfish)
set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/validation/towfish_test.cpp PROPERTIES
                            COMPILE_DEFINITIONS CABLENET_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")

if(CABLENET_FUZZ)
  add_executable(cablenet_fuzz_loader ${CMAKE_SOURCE_DIR}/tests/fuzz/loader_fuzz.cpp)
  target_link_libraries(cablenet_fuzz_loader PRIVATE cablenet_lib)
  target_compile_options(cablenet_fuzz_loader PRIVATE ${CABLENET_WARNINGS})
  target_compile_definitions(cablenet_fuzz_loader PRIVATE CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(cablenet_fuzz_loader PRIVATE -fsanitize=fuzzer)
  # --resume on mutated checkpoints, through the command itself (apps/commands.cpp).
  add_executable(cablenet_fuzz_resume ${CMAKE_SOURCE_DIR}/tests/fuzz/resume_fuzz.cpp)
  target_link_libraries(cablenet_fuzz_resume PRIVATE cablenet_cli)
  target_compile_options(cablenet_fuzz_resume PRIVATE ${CABLENET_WARNINGS})
  target_link_options(cablenet_fuzz_resume PRIVATE -fsanitize=fuzzer)
endif()

# Test groups, so that a failure names its group and each stays small.
foreach(group unit conformance validation cli reliability)
  add_test(NAME ${group} COMMAND cablenet_tests "[${group}]")
  set_tests_properties(${group} PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# The topology JSON Schema against the shipped files and the broken-topology table (Debian's python3-jsonschema).
add_test(NAME schema COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/reliability/schema_check.py ${CMAKE_SOURCE_DIR}
                                $<TARGET_FILE:cablenet>)
# The VTK output read back with the VTK library itself against the CSVs (Debian's python3-vtk9).
add_test(NAME vtk COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/vtk/vtk_check.py $<TARGET_FILE:cablenet>
                          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/vtk_check)
# A study under `mpirun -n 2` against the same study in one process (docs/studies.md, "Across machines").
add_test(NAME mpi COMMAND bash ${CMAKE_SOURCE_DIR}/tests/mpi/mpi_study_check.sh $<TARGET_FILE:cablenet>
                          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/mpi_study_check ${CABLENET_MPI})
set_tests_properties(mpi PROPERTIES LABELS mpi SKIP_RETURN_CODE 77)
if(CABLENET_MPI)
  add_dependencies(cablenet_tests cablenet_study_mpi)  # built with what the tests run
endif()
# examples/paper/make_figures.sh, the paper's figures, on a 20 s run (Debian's python3-matplotlib).
add_test(NAME paper_figures COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/make_figures_check.sh $<TARGET_FILE:cablenet>
                                    ${CMAKE_BINARY_DIR}/paper_figures_check)

# `cmake --install build --prefix P`: the program, the library, its headers and a CMake package,
# so that an outside project does find_package(cablenet 0.2 REQUIRED) and links
# cablenet::cablenet (docs/extending.md).
set_target_properties(cablenet cablenet_conformance PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS cablenet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scripts/plot_results.py scripts/plot_study.py DESTINATION ${CABLENET_SCRIPTS_DIR})
install(TARGETS cablenet_lib cablenet_conformance EXPORT cablenetTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(DIRECTORY conformance core elements io run solver study topologies DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cablenet
        FILES_MATCHING PATTERN "*.hpp")
include(CMakePackageConfigHelpers)
set(CABLENET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cablenet)
install(EXPORT cablenetTargets NAMESPACE cablenet:: DESTINATION ${CABLENET_CMAKE_DIR})
configure_package_config_file(cmake/cablenetConfig.cmake.in ${CMAKE_BINARY_DIR}/cablenetConfig.cmake
                              INSTALL_DESTINATION ${CABLENET_CMAKE_DIR})
# Before 1.0 a minor version may break the API: 0.2 is compatible with 0.2.x only.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cablenetConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cablenetConfig.cmake ${CMAKE_BINARY_DIR}/cablenetConfigVersion.cmake
        DESTINATION ${CABLENET_CMAKE_DIR})

# The Python module `import cablenet` and its tests (python/, docs/python.md).
add_subdirectory(python)
