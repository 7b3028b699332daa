# One Google Benchmark binary per bench/<name>_bench.cpp, linked to vh::<name>
# when there is such a module.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS benches)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" module ${stem})
  add_executable(bench_${module} ${src})
  target_link_libraries(bench_${module} PRIVATE benchmark::benchmark vh::warnings)
  if(TARGET vh::${module})
    target_link_libraries(bench_${module} PRIVATE vh::${module})
  endif()
endforeach()

# bench_parser reads the development corpus and its scene from the source tree.
target_compile_definitions(bench_parser PRIVATE VH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_parser PRIVATE ${PROJECT_SOURCE_DIR}/tests/parser)

# bench_startup links no module: it runs the vhuman binary as whole processes.
target_compile_definitions(bench_startup PRIVATE VH_VHUMAN="$<TARGET_FILE:vhuman>"
                                                 VH_STARTUP_STORY="${CMAKE_CURRENT_SOURCE_DIR}/startup.story")
add_dependencies(bench_startup vhuman)

# vh_bench_report (bench/report/): the benchmarks' JSON output -> the generated
# section of docs/performance.md and docs/perf/crowd_scaling.svg. It names the
# compiler and build type of this tree, which built the benchmarks too.
add_executable(vh_bench_report report/report.cpp)
target_link_libraries(vh_bench_report PRIVATE vh::par nlohmann_json::nlohmann_json CLI11::CLI11 vh::warnings)
target_compile_definitions(vh_bench_report PRIVATE
  VH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" VH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
