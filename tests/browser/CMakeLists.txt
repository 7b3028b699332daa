# The live view (`vhuman serve`, docs/viewer.md): node scripts against the
# running server, and the page in Debian's chromium through playwright-core
# (both installed by scripts/setup.sh: node and npm packages into BUILD/npm).
find_program(VH_NODE node REQUIRED)
set(vh $<TARGET_FILE:vhuman>)
set(here ${CMAKE_CURRENT_SOURCE_DIR})

# The page's interpolation and trace reading, without a browser.
add_test(NAME browser.stream_js COMMAND ${VH_NODE} --test ${here}/stream_test.mjs)
set_tests_properties(browser.stream_js PROPERTIES TIMEOUT 60)

# In chromium: no console errors, the agents' meshes, "ava, walk to the lamp"
# moves her toward it, a clarification question and its answer, pause and
# speed. 77 (skip) only when there is no /usr/bin/chromium.
add_test(NAME browser.live_view
         COMMAND ${VH_NODE} ${here}/view_test.mjs ${vh} ${VH_NPM_DIR}/node_modules ${CMAKE_CURRENT_BINARY_DIR}/live-view.png)
set_tests_properties(browser.live_view PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)

# A finished run played back: every agent's meshes, gaze shifts on the
# timeline, scrubbing moves the agents and rebuilds the log, Play plays.
add_test(NAME browser.replay
         COMMAND ${VH_NODE} ${here}/replay_test.mjs ${vh} ${VH_NPM_DIR}/node_modules
                 ${PROJECT_SOURCE_DIR}/tests/cli/data/gltf.story ${CMAKE_CURRENT_BINARY_DIR}/replay ${CMAKE_CURRENT_BINARY_DIR}/replay.png)
set_tests_properties(browser.replay PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)

# Requests a page would not send get a 4xx with a message; no path reaches
# the file system.
add_test(NAME serve.requests COMMAND ${VH_NODE} ${here}/requests_test.mjs ${vh})
set_tests_properties(serve.requests PROPERTIES TIMEOUT 120)

# The short load test: 25 viewers and 5 that never read, for 5 s (the 30 s,
# 50-viewer run is docs/reliability.md's, by hand).
add_test(NAME serve.load_short COMMAND ${VH_NODE} ${here}/load_test.mjs ${vh} --clients 25 --seconds 5 --stalled 5)
set_tests_properties(serve.load_short PROPERTIES TIMEOUT 120)

# Usage errors exit 2 before anything listens; a port that cannot be had, 1.
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
add_test(NAME serve.bad_port COMMAND ${expect} 2 "--port" ${vh} serve --port 70000)
add_test(NAME serve.bad_speed COMMAND ${expect} 2 "--speed" ${vh} serve --speed 9)
add_test(NAME serve.demo_and_story COMMAND ${expect} 2 "excludes" ${vh} serve --demo ${PROJECT_SOURCE_DIR}/tests/cli/data/passing.story)
add_test(NAME serve.bad_story COMMAND ${expect} 2 "bad.story:3:[0-9]+: error" ${vh} serve ${PROJECT_SOURCE_DIR}/tests/cli/data/bad.story)
add_test(NAME serve.bad_host COMMAND ${expect} 1 "cannot listen on 203.0.113.7" ${vh} serve --host 203.0.113.7 --port 0)
add_test(NAME serve.replay_not_a_run COMMAND ${expect} 2 "scene.glb: error: cannot open" ${vh} serve --replay ${here})
add_test(NAME serve.replay_and_story COMMAND ${expect} 2 "excludes" ${vh} serve --replay ${here} ${PROJECT_SOURCE_DIR}/tests/cli/data/passing.story)
set_tests_properties(serve.bad_port serve.bad_speed serve.demo_and_story serve.bad_story serve.bad_host
                     serve.replay_not_a_run serve.replay_and_story PROPERTIES TIMEOUT 60)
