# Command-line smoke tests: the vhuman binary as a user runs it.
set(vh $<TARGET_FILE:vhuman>)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(work ${CMAKE_CURRENT_BINARY_DIR})

function(vh_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND ${expect} ${code} ${pattern} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

vh_cli_test(version 0 "^vhuman [0-9]+\\.[0-9]+\\.[0-9]+" ${vh} --version)
vh_cli_test(help 0 "run.*storyboard" ${vh} --help)
vh_cli_test(bad_flag 2 "--frobnicate" ${vh} --frobnicate)
vh_cli_test(bad_fps 2 "fps" ${vh} run --fps 0)
vh_cli_test(parse 0 "\"action\": \"walk\"" ${vh} parse walk to the table)
vh_cli_test(parse_unknown_word 2 "frobnicate" ${vh} parse frobnicate the table)
vh_cli_test(scene_default 0 "agent +ava" ${vh} scene)
vh_cli_test(scene_bad 2 "bad_scene.json:4:[0-9]+: error: .*shape" ${vh} scene ${data}/bad_scene.json)
vh_cli_test(run_demo 0 "wrote .*trace.json" ${vh} run --out ${work}/demo)
vh_cli_test(run_bad_story 2 "bad.story:3:[0-9]+: error" ${vh} run ${data}/bad.story --out ${work}/bad)

add_test(NAME cli.piped_repl
         COMMAND sh -c "printf 'ava, walk to the table\\n:agents\\nben, where is the ball?\\n' | \"$0\" 2>&1" ${vh})
set_tests_properties(cli.piped_repl PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "ava: starts to walk to the table.*ava at \\(.*ben: \"The ball is")

add_test(NAME cli.parse_json_lines
         COMMAND sh -c "printf 'walk to the door\\nlook at the lamp\\n' | \"$0\" parse --json" ${vh})
set_tests_properties(cli.parse_json_lines PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "^\\{[^\n]*\"input\":\"walk to the door\"[^\n]*\n\\{[^\n]*\"input\":\"look at the lamp\"")

add_test(NAME cli.deterministic COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deterministic.sh ${vh} ${work}/det)
set_tests_properties(cli.deterministic PROPERTIES TIMEOUT 300)

add_test(NAME cli.no_partial_output
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_partial_output.sh ${vh} ${work}/partial ${data}/bad.story)
set_tests_properties(cli.no_partial_output PROPERTIES TIMEOUT 60)
add_test(NAME cli.readonly_out COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readonly_out.sh ${vh} ${work}/readonly)
set_tests_properties(cli.readonly_out PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "^refused: ")

# `vhuman test`: the closing line, the exit codes, and a failure report that
# names the line, what was expected and what happened.
vh_cli_test(test_passes 0 "^1 passed, 0 failed$" ${vh} test ${data}/passing.story)
vh_cli_test(test_fails 1 "^1 passed, 1 failed$" ${vh} test ${data}/failing.story)
vh_cli_test(test_failure_names_its_line 1 "failing.story:3:1: expect by 1: ava is near the lamp$" ${vh} test ${data}/failing.story)
vh_cli_test(test_failure_links_its_replay 1 "watch it: vhuman run .*failing.story --out OUT && vhuman serve --replay OUT, then http://127.0.0.1:8017/#t=1\\.00$" ${vh} test ${data}/failing.story)
vh_cli_test(test_failure_says_what_happened 1 "^  happened: .* [0-9.]+ m from the lamp$" ${vh} test ${data}/failing.story)
vh_cli_test(test_malformed 2 "bad.story:3:[0-9]+: error" ${vh} test ${data}/bad.story)
vh_cli_test(test_needs_a_story 2 "stories" ${vh} test)

# Every storyboard in scripts/ and scripts/tests/ is a test of its own.
file(GLOB vh_stories CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.story ${PROJECT_SOURCE_DIR}/scripts/tests/*.story)
foreach(story ${vh_stories})
  get_filename_component(name ${story} NAME_WE)
  add_test(NAME story.${name} COMMAND ${vh} test ${story})
  set_tests_properties(story.${name} PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "[0-9]+ passed, 0 failed")
endforeach()

# scene.glb passes the Khronos glTF validator (npm gltf-validator, installed by
# scripts/setup.sh into BUILD/npm) with zero errors.
set(VH_NPM_DIR ${PROJECT_BINARY_DIR}/npm CACHE PATH "where scripts/setup.sh installs npm packages")
add_test(NAME cli.gltf_valid
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_valid.sh ${vh} ${work}/gltf ${data}/gltf.story ${VH_NPM_DIR}/node_modules)
set_tests_properties(cli.gltf_valid PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION ": 0 errors")
# three.js's GLTFLoader (npm three) finds each agent's SkinnedMesh, its
# Skeleton and its one AnimationClip, as long as the story (gltf_three.mjs).
add_test(NAME cli.gltf_three_skinned
         COMMAND sh -c "\"$0\" run \"$1\" --out \"$2\" >/dev/null && node \"$3\" \"$4\" \"$2\""
                 ${vh} ${data}/gltf.story ${work}/three ${CMAKE_CURRENT_SOURCE_DIR}/gltf_three.mjs
                 ${VH_NPM_DIR}/node_modules)
set_tests_properties(cli.gltf_three_skinned PROPERTIES TIMEOUT 120)

# `vhuman run` writes every output it lists.
vh_cli_test(run_writes_bvh_and_glb 0 "wrote .*/ava\\.bvh" ${vh} run ${data}/gltf.story --out ${work}/outputs --sheet 30)
add_test(NAME cli.run_writes_sheet
         COMMAND sh -c "\"$0\" run \"$1\" --out \"$2\" --sheet 30 >/dev/null && head -c 4 \"$2/sheet.png\" | tail -c 3 && echo && head -c 4 \"$2/scene.glb\" && echo && test -s \"$2/cleo.bvh\" && echo bvh"
                 ${vh} ${data}/gltf.story ${work}/sheet)
set_tests_properties(cli.run_writes_sheet PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "^PNG\nglTF\nbvh")

# The BVH loads in assimp (Debian's assimp-utils, installed by scripts/setup.sh):
# every joint a node (27 joints, HeadTop and the end sites), one animation channel per joint.
add_test(NAME cli.bvh_loads_in_assimp
         COMMAND sh -c "\"$0\" run --out \"$1\" >/dev/null && assimp info \"$1/ava.bvh\""
                 ${vh} ${work}/assimp)
set_tests_properties(cli.bvh_loads_in_assimp PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "Animations: +1\n.*Animation Channels: +28")

# The PNG writer is a plugin (io/CMakeLists.txt), so a process that writes no
# image never loads OpenImageIO.
set(plugin $<TARGET_FILE:vh_image_oiio>)
add_test(NAME cli.no_oiio_linked COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_oiio_linked.sh ${vh} ${plugin})
set_tests_properties(cli.no_oiio_linked PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "none OpenImageIO")
add_test(NAME cli.image_plugin_beside_binary
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/image_plugin.sh ${vh} ${plugin} ${work}/plugin ${data}/gltf.story)
set_tests_properties(cli.image_plugin_beside_binary PROPERTIES TIMEOUT 120)
# A plugin that is missing or is not one: an error naming the path, exit 1, no crash.
vh_cli_test(image_plugin_missing 1 "^  /nonexistent/libvh_image_oiio\\.so: cannot open shared object file"
            env VH_IMAGE_PLUGIN=/nonexistent/libvh_image_oiio.so ${vh} run ${data}/gltf.story --out ${work}/noplugin --frames 30)
vh_cli_test(image_plugin_not_a_library 1 "^  .*/passing\\.story: invalid ELF header"
            env VH_IMAGE_PLUGIN=${data}/passing.story ${vh} run ${data}/gltf.story --out ${work}/badplugin --sheet 30)
# No image asked for, no plugin needed.
vh_cli_test(image_plugin_not_needed 0 "wrote .*/scene\\.glb"
            env VH_IMAGE_PLUGIN=/nonexistent/libvh_image_oiio.so ${vh} run ${data}/gltf.story --out ${work}/noimages)

# Memory flat in simulated time (issue #19, docs/reliability.md): a 15-minute
# run of two agents with all its outputs peaks within 15 MB of a 1-minute one
# (were the poses kept, they alone would add about 75 MB). Not under
# AddressSanitizer, whose quarantine makes RSS meaningless.
if(NOT ASAN)
  add_executable(peak_rss peak_rss.cpp)
  target_link_libraries(peak_rss PRIVATE vh::warnings)
  add_test(NAME cli.long_run_memory_flat
           COMMAND peak_rss 15 ${data}/memory/minute.story ${data}/memory/quarter_hour.story -- ${vh} ${work}/memory)
  set_tests_properties(cli.long_run_memory_flat PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "peak_rss: flat")
endif()

# Piped REPL (issue #14 part 6): a line that cannot be carried out goes to
# stderr and makes the exit status 1; comments and bare quit work.
add_test(NAME cli.piped_repl_errors
         COMMAND sh -c "printf '# a comment\\nava, walk to the tabel\\n' | \"$0\" 2>&1 >/dev/null; echo \"exit=$?\"" ${vh})
set_tests_properties(cli.piped_repl_errors PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "Did you mean 'table'.*exit=1")
add_test(NAME cli.piped_repl_quit
         COMMAND sh -c "printf 'help\\nquit\\nava, wave\\n' | \"$0\"; echo \"exit=$?\"" ${vh})
set_tests_properties(cli.piped_repl_quit PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "Commands:.*exit=0" FAIL_REGULAR_EXPRESSION "starts to wave")

# The interactive REPL in a real pseudo-terminal (issue #14 part 6): Tab by
# context, Ctrl-C stops a run, keys typed during it are not echoed, Ctrl-C
# twice at an empty prompt quits. forkpty is in Debian's libc (libutil).
add_executable(repl_terminal repl_terminal.cpp)
target_link_libraries(repl_terminal PRIVATE vh::warnings util)
add_test(NAME cli.repl_terminal COMMAND repl_terminal ${vh})
set_tests_properties(cli.repl_terminal PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "repl_terminal: ok")
