add_executable(vhuman main.cpp repl.cpp bml_command.cpp)
target_link_libraries(vhuman PRIVATE vh::runtime vh::io vh::data CLI11::CLI11 PkgConfig::READLINE vh::warnings)
target_compile_definitions(vhuman PRIVATE VH_VERSION="${PROJECT_VERSION}")
# The PNG writer plugin (io/CMakeLists.txt) beside the binary, where vhuman
# looks for it first, so this folder works on its own.
set_target_properties(vh_image_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
