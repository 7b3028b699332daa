# The live view's page (app/web/), embedded like data/; three.js is served
# from the npm package scripts/setup.sh installs into the build folder.
file(GLOB VH_WEB_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
vh_embed(vh_web FILES ${VH_WEB_FILES} NAMESPACE vh::app::web HEADER web_assets.h)
# cpp-httplib: Debian's libcpp-httplib-dev ships it split into a header and a
# shared library built with TLS and compression, so it is linked through its
# pkg-config file (whose flags make the header match the library). Only
# web_server.cpp includes it.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
set(VH_NPM_DIR ${PROJECT_BINARY_DIR}/npm CACHE PATH "where scripts/setup.sh installs npm packages")

add_executable(vhuman main.cpp repl.cpp serve.cpp live.cpp broadcast.cpp web_server.cpp replay.cpp bml_command.cpp ${vh_web_EMBEDDED_SOURCE})
target_include_directories(vhuman PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vhuman PRIVATE vh::runtime vh::io vh::data CLI11::CLI11 PkgConfig::READLINE PkgConfig::HTTPLIB Threads::Threads
                                     vh::warnings)
target_compile_definitions(vhuman PRIVATE VH_VERSION="${PROJECT_VERSION}"
                                          VH_THREE_DIR="${VH_NPM_DIR}/node_modules/three")
# The PNG writer plugin (io/CMakeLists.txt) beside the binary, where vhuman
# looks for it first, so this folder works on its own.
set_target_properties(vh_image_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
