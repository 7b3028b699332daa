include(GoogleTest)
find_package(GTest REQUIRED)

# One GoogleTest binary per module: tests/<module>/*.cpp.
function(vh_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE vh::${module} GTest::gtest_main vh::warnings ${ARGN})
  target_compile_definitions(test_${module} PRIVATE VH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${module} PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 60)
endfunction()

foreach(m base par world parser motion attention planner io runtime)
  vh_module_tests(${m})
endforeach()

add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(soak)
add_subdirectory(bench_report)
add_subdirectory(badinput)
add_subdirectory(browser)
add_subdirectory(bml)
