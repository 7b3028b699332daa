# Fuzz targets (docs/reliability.md). Every target's LLVMFuzzerTestOneInput is
# built twice:
#  * always: fuzz_replay_<target>, with replay_main.cpp, as the CTest test
#    fuzz.<target> that replays the seed corpus and the saved regressions;
#  * with -DVH_FUZZ=ON (clang only; tests/fuzz/run.sh): fuzz_<target> linked
#    with libFuzzer. The whole tree should then be configured with -DASAN=ON and
#    CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link so the libraries carry coverage.
option(VH_FUZZ "Build the libFuzzer targets (clang)" OFF)

set(vh_fuzz_targets parser story scene bvh sim)
set(vh_fuzz_lib_parser vh::parser)
set(vh_fuzz_lib_story vh::runtime)
set(vh_fuzz_lib_scene vh::world)
set(vh_fuzz_lib_bvh vh::io)
set(vh_fuzz_lib_sim vh::runtime)

if(VH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VH_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

foreach(t ${vh_fuzz_targets})
  add_executable(fuzz_replay_${t} replay_main.cpp fuzz_${t}.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE ${vh_fuzz_lib_${t}} vh::warnings)
  add_test(NAME fuzz.${t}
           COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  set_tests_properties(fuzz.${t} PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "[1-9][0-9]* inputs replayed")
  if(VH_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ${vh_fuzz_lib_${t}} vh::warnings)
  endif()
endforeach()
