add_executable(vhuman main.cpp repl.cpp)
target_link_libraries(vhuman PRIVATE vh::runtime vh::io vh::data CLI11::CLI11 PkgConfig::READLINE vh::warnings)
target_compile_definitions(vhuman PRIVATE VH_VERSION="${PROJECT_VERSION}")
