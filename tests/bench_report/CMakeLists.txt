# vh_bench_report (bench/report/) run on committed Google Benchmark JSON
# fixtures in data/. The tool is only built with the benchmarks, so is this test.
if(NOT VH_BUILD_BENCH)
  return()
endif()
add_executable(test_bench_report bench_report_test.cpp)
target_link_libraries(test_bench_report PRIVATE GTest::gtest_main vh::warnings)
target_compile_definitions(test_bench_report PRIVATE
  VH_BENCH_REPORT="$<TARGET_FILE:vh_bench_report>"
  VH_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(test_bench_report vh_bench_report)
gtest_discover_tests(test_bench_report PROPERTIES TIMEOUT 60 DISCOVERY_TIMEOUT 60)
