# One Google Benchmark binary per bench/<name>_bench.cpp, linked to vh::<name>.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS benches)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" module ${stem})
  add_executable(bench_${module} ${src})
  target_link_libraries(bench_${module} PRIVATE vh::${module} benchmark::benchmark vh::warnings)
endforeach()
