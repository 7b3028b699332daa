# Bad input, end to end (docs/reliability.md): one CTest test per row of
# cases.jsonl, each running the built vhuman binary in a fresh folder.
add_executable(test_badinput badinput_test.cpp)
target_link_libraries(test_badinput PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json vh::warnings)
target_compile_definitions(test_badinput PRIVATE VH_VHUMAN="$<TARGET_FILE:vhuman>"
                           VH_BADINPUT_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases.jsonl")
add_dependencies(test_badinput vhuman)
# The driver kills a row after 60 s; CTest's limit is only a backstop.
gtest_discover_tests(test_badinput TEST_PREFIX badinput. NO_PRETTY_VALUES PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 60)
# The test list comes from the table: a changed table rebuilds and rediscovers.
set_property(SOURCE badinput_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.jsonl)
