# BML 1.0 realizer tests (docs/bml.md): measured feedback times of the blocks
# in data/, the reader's bad-input rows, and `vhuman bml` / stories as a user runs them.
add_executable(test_bml bml_test.cpp bml_body_test.cpp)
target_link_libraries(test_bml PRIVATE vh::runtime GTest::gtest_main nlohmann_json::nlohmann_json vh::warnings)
target_compile_definitions(test_bml PRIVATE VH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_bml TEST_PREFIX bml. PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 60)

set(vh $<TARGET_FILE:vhuman>)
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(vh_bml_cli name code pattern)
  add_test(NAME bml.cli.${name} COMMAND ${expect} ${code} ${pattern} ${ARGN})
  set_tests_properties(bml.cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

vh_bml_cli(speech_nods 0 "syncPointProgress id=\"bml1:h1:stroke\" characterId=\"ava\" time=" ${vh} bml ${data}/speech_nods.xml)
vh_bml_cli(speech_wav 0 "wrote .*/ava.wav" ${vh} bml ${data}/speech_nods.xml --out ${CMAKE_CURRENT_BINARY_DIR}/speech)
vh_bml_cli(two_files_append 0 "blockProgress id=\"a2:end\"" ${vh} bml ${data}/append1.xml ${data}/append2.xml)
vh_bml_cli(out_trace 0 "wrote .*trace.json" ${vh} bml ${data}/empty.xml --out ${CMAKE_CURRENT_BINARY_DIR}/out)
vh_bml_cli(malformed 2 "malformed.xml:3:3: error: malformed XML" ${vh} bml ${data}/malformed.xml)
vh_bml_cli(no_id 2 "no_id.xml:1:2: error: a <bml> block needs an id" ${vh} bml ${data}/no_id.xml)
vh_bml_cli(all_errors_listed 2 "no_id.xml:1:2: error" ${vh} bml ${data}/malformed.xml ${data}/no_id.xml)
vh_bml_cli(cycle 1 "type=\"constraint\".*h1, h2 form a cycle" ${vh} bml ${data}/cycle.xml)
vh_bml_cli(unknown_character 1 "type=\"unknown_character\".*did you mean .ava." ${vh} bml ${data}/unknown_character.xml)
vh_bml_cli(missing_file 2 "nothere.xml" ${vh} bml ${data}/nothere.xml)
vh_bml_cli(bad_character 2 "--character.*no agent named 'eva'" ${vh} bml --character eva ${data}/empty.xml)

# Stories mixing BML and English, checked by their expect lines.
foreach(story mixed replace)
  add_test(NAME bml.story.${story} COMMAND ${vh} test ${data}/${story}.story)
  set_tests_properties(bml.story.${story} PROPERTIES TIMEOUT 120)
endforeach()
vh_bml_cli(story_bad_block 2 "bad_block.story:2:[0-9]+: error: .*needs an id" ${vh} test ${data}/bad_block.story)
