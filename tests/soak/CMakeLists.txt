# Soak test (docs/reliability.md): vh_soak drives many agents with a seeded
# random instruction stream and checks invariants every tick. CTest runs a short
# version; the full one is a documented command.
add_executable(vh_soak soak.cpp)
target_link_libraries(vh_soak PRIVATE vh::runtime vh::warnings)
add_test(NAME soak.short COMMAND vh_soak --agents 10 --seconds 30 --seed 1)
set_tests_properties(soak.short PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "soak: passed")
# The memory check must catch a leak: the soak itself keeps 32 MB over the
# second half of a short run, and must fail naming the growth. Not under
# AddressSanitizer, whose quarantine makes RSS meaningless (soak.cpp).
if(NOT ASAN)
  add_test(NAME soak.memory_check_catches_growth COMMAND vh_soak --agents 2 --seconds 4 --seed 1 --hold 32)
  set_tests_properties(soak.memory_check_catches_growth PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "resident memory grew by 3[0-9]\\.[0-9] MB over the second half")
endif()
