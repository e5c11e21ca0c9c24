# The towfish plug-in, built against the installed cablenet package only (README.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/cablenet/is/installed && cmake --build build
#   (cd build && ctest)                      # the conformance kit on the towfish
#   cablenet run towfish_tow.json            # its "plugins" key names build/towfish.so
cmake_minimum_required(VERSION 3.20)
project(cablenet_towfish CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(cablenet 0.2 REQUIRED)

# The plug-in: towfish.so in the build folder, the path towfish_tow.json names.
add_library(towfish MODULE towfish.cpp)
target_link_libraries(towfish PRIVATE cablenet::cablenet)
set_target_properties(towfish PROPERTIES PREFIX "")
target_compile_options(towfish PRIVATE -Wall -Wextra)

# Its conformance test: the checks every built-in element passes, on the towfish in its tow.
add_executable(towfish_conformance towfish_conformance.cpp)
target_link_libraries(towfish_conformance PRIVATE cablenet::conformance)
target_compile_options(towfish_conformance PRIVATE -Wall -Wextra)
enable_testing()
add_test(NAME towfish_conformance
         COMMAND towfish_conformance $<TARGET_FILE:towfish> ${CMAKE_CURRENT_SOURCE_DIR}/towfish_tow.json)
