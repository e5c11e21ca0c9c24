cmake_minimum_required(VERSION 3.20)
project(cablenet VERSION 0.1.0 LANGUAGES CXX)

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

# The commit the binary was built from, recorded in every run's summary.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE CABLENET_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CABLENET_COMMIT)
  set(CABLENET_COMMIT unknown)
endif()

set(CABLENET_WARNINGS -Wall -Wextra)

file(GLOB_RECURSE CABLENET_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/solver/*.cpp
     ${CMAKE_SOURCE_DIR}/elements/*.cpp ${CMAKE_SOURCE_DIR}/topologies/*.cpp
     ${CMAKE_SOURCE_DIR}/io/*.cpp)
add_library(cablenet_lib STATIC ${CABLENET_SOURCES})
target_include_directories(cablenet_lib PUBLIC ${CMAKE_SOURCE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(cablenet_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      ${KLU_LIBRARY} ${AMD_LIBRARY} ${COLAMD_LIBRARY} ${BTF_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})
target_compile_options(cablenet_lib PRIVATE ${CABLENET_WARNINGS})
target_compile_definitions(cablenet_lib PUBLIC CABLENET_VERSION="${PROJECT_VERSION}"
                           CABLENET_COMMIT="${CABLENET_COMMIT}"
                           CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB_RECURSE CABLENET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_executable(cablenet ${CABLENET_APP_SOURCES})
target_link_libraries(cablenet PRIVATE cablenet_lib)
target_compile_options(cablenet PRIVATE ${CABLENET_WARNINGS})

enable_testing()
file(GLOB_RECURSE CABLENET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(cablenet_tests ${CABLENET_TEST_SOURCES})
target_link_libraries(cablenet_tests PRIVATE cablenet_lib Catch2::Catch2)
target_compile_options(cablenet_tests PRIVATE ${CABLENET_WARNINGS})
target_compile_definitions(cablenet_tests PRIVATE CABLENET_BINARY="$<TARGET_FILE:cablenet>")
add_dependencies(cablenet_tests cablenet)

# Test groups, so that a failure names its group and each stays small.
foreach(group unit conformance validation cli reliability)
  add_test(NAME ${group} COMMAND cablenet_tests "[${group}]")
  set_tests_properties(${group} PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} SKIP_RETURN_CODE 4)
endforeach()
