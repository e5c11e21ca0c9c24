# Google Benchmark micro-benchmarks (docs/performance.md). Built only when Debian's
# libbenchmark-dev (or another benchmark package) is found; nothing else depends on them.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(cablenet_microbench ${CMAKE_CURRENT_SOURCE_DIR}/micro_bench.cpp)
  target_link_libraries(cablenet_microbench PRIVATE cablenet_lib benchmark::benchmark)
  target_compile_options(cablenet_microbench PRIVATE ${CABLENET_WARNINGS})
  target_compile_definitions(cablenet_microbench PRIVATE CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
else()
  message(STATUS "Google Benchmark not found: bench/cablenet_microbench is not built")
endif()

# The towfish plug-in against the same source built in (docs/performance.md, "Plug-in bodies").
add_executable(cablenet_towfish_bench ${CMAKE_CURRENT_SOURCE_DIR}/towfish_bench.cpp
                                      ${CMAKE_SOURCE_DIR}/examples/custom_body/towfish.cpp)
target_include_directories(cablenet_towfish_bench PRIVATE ${CMAKE_SOURCE_DIR}/examples/custom_body)
target_link_libraries(cablenet_towfish_bench PRIVATE cablenet_lib)
target_compile_options(cablenet_towfish_bench PRIVATE ${CABLENET_WARNINGS})
target_compile_definitions(cablenet_towfish_bench PRIVATE CABLENET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           CABLENET_TOWFISH_PLUGIN="$<TARGET_FILE:cablenet_test_plugin_towfish>")
add_dependencies(cablenet_towfish_bench cablenet_test_plugin_towfish)
